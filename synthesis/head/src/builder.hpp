// Mesh assembly with OpenMesh: every part is added as a closed grid (two poles joined by rings
// of equal size). OpenMesh's add_face refuses complex (non-manifold) configurations, so a
// successful build is already a manifold check; the winding is chosen from the signed volume so
// that every part's triangles are counter-clockwise seen from outside.
#pragma once
#include <vector>

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <glm/vec3.hpp>

#include "head_impl.hpp"

namespace vl::head {

using OMesh = OpenMesh::TriMesh_ArrayKernelT<>;

struct Builder {
  OMesh mesh;
  std::vector<VertexInfo> info;
  std::vector<Material> material;

  std::uint32_t add_vertex(const glm::dvec3& p, Material m, const VertexInfo& vi);
  void add_triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c);

  /// A closed surface: pole0, rings[0..n) (each of the same size, ordered around), pole1.
  /// Vertices are added in that order (pole0 first). Materials and infos come from the callbacks.
  struct Grid {
    glm::dvec3 pole0, pole1;
    std::vector<std::vector<glm::dvec3>> rings;
    /// Split each quad along the diagonal that mirrors the other side's about x = 0 (quads
    /// with x < 0 take the other diagonal), so a mirror-symmetric grid gets a mirror-symmetric
    /// triangulation (the tongue: its EPG contacts and collisions must be symmetric).
    bool mirror_diagonals = false;
  };
  template <class MaterialFn, class InfoFn>
  Range add_closed_grid(const Grid& g, MaterialFn material_of, InfoFn info_of);

  /// Flattens into a drawable mesh (vertex order = insertion order).
  HeadMesh flatten() const;
};

double signed_volume(const Builder::Grid& g);

// The build steps, in the order Head's constructor runs them (each records its part ranges).
void build_skin(Builder& b, Head::Impl& impl);    // skin.cpp
void build_teeth(Builder& b, Head::Impl& impl);   // parts.cpp
void build_gums(Builder& b, Head::Impl& impl);    // parts.cpp
void build_tongue(Builder& b, Head::Impl& impl);  // tongue.cpp
void build_eyes(Builder& b, Head::Impl& impl);    // parts.cpp
void build_palate(Builder& b, Head::Impl& impl);  // palate.cpp: hard palate, then the velum
void build_pharynx(Builder& b, Head::Impl& impl); // pharynx.cpp: the wall the raised velum meets
void build_fields(Head::Impl& impl);              // fields.cpp: parameter weights and vectors
/// The tongue parameters' terms per tongue vertex (tongue part order), tongue.cpp: fields.cpp
/// stores them as the tongue's entries.
std::vector<std::vector<FieldEntry>> tongue_fields(const Head::Impl& impl);

/// One cross-section of a gum band (parts.cpp) at arc length s along its arch (s < 0: the
/// head's right side, x < 0): the band's centre, the arch's tangent (pointing away from the
/// midline) and outward (labial) directions, and the band's elliptical half-axes.
struct GumStation {
  glm::dvec3 centre{0.0}, tangent{0.0}, outward{0.0};
  double half_width_mm = 0.0, half_height_mm = 0.0;
};
GumStation gum_station(bool upper, double s_mm);
/// Incisal / occlusal edge centre of upper tooth k (0 = central incisor .. 5 = first molar,
/// 6 = second molar) on the head's left side (x > 0).
glm::dvec3 upper_tooth_edge_mm(int k);
/// |s| of a gum band's last station (1 mm short of the last molar's distal face).
double gum_band_end_mm(bool upper);

/// z of the mouth's arch at x: -8 (|x| / 25)^3 (the lips follow the dental arch, broad and flat
/// across the incisors, then curving back to the corners ~8 mm behind).
double mouth_arch_z(double x_mm);
/// Weight of the lower lip side for column angle phi: 1 below, 0 above, 0.5 at the corners.
double lower_side_weight(double phi);

template <class MaterialFn, class InfoFn>
Range Builder::add_closed_grid(const Grid& g, MaterialFn material_of, InfoFn info_of) {
  const int n = static_cast<int>(g.rings.size());
  const int m = static_cast<int>(g.rings.front().size());
  const std::uint32_t first = static_cast<std::uint32_t>(info.size());
  // ring -1 is pole0, ring n is pole1.
  add_vertex(g.pole0, material_of(-1, 0), info_of(-1, 0));
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < m; ++c) add_vertex(g.rings[r][c], material_of(r, c), info_of(r, c));
  add_vertex(g.pole1, material_of(n, 0), info_of(n, 0));
  const bool flip = signed_volume(g) < 0.0;
  auto tri = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    if (flip) add_triangle(a, c, b); else add_triangle(a, b, c);
  };
  auto at = [&](int r, int c) { return first + 1u + static_cast<std::uint32_t>(r * m + (c % m)); };
  const std::uint32_t p0 = first, p1 = first + 1u + static_cast<std::uint32_t>(n * m);
  for (int c = 0; c < m; ++c) tri(p0, at(0, c), at(0, c + 1));
  for (int r = 0; r + 1 < n; ++r)
    for (int c = 0; c < m; ++c) {
      const double centre_x = g.rings[r][c].x + g.rings[r][(c + 1) % m].x + g.rings[r + 1][c].x + g.rings[r + 1][(c + 1) % m].x;
      if (g.mirror_diagonals && centre_x < 0.0) {
        tri(at(r, c), at(r + 1, c), at(r, c + 1));
        tri(at(r + 1, c), at(r + 1, c + 1), at(r, c + 1));
      } else {
        tri(at(r, c), at(r + 1, c), at(r + 1, c + 1));
        tri(at(r, c), at(r + 1, c + 1), at(r, c + 1));
      }
    }
  for (int c = 0; c < m; ++c) tri(at(n - 1, c), p1, at(n - 1, c + 1));
  return Range{first, static_cast<std::uint32_t>(info.size())};
}

}  // namespace vl::head
