// Internals of vl::head::Head shared by the builder, the deformation and the geometric tests.
//
// The mesh is assembled in parts (skin first, then teeth, tongue, eyes); each part is a
// contiguous range of vertices and triangles of the flattened HeadMesh. The skin is one
// closed genus-0 surface built as rings around the mouth (see skin.cpp); its vertices carry
// their ring/column so that the parameter fields (fields.cpp) can tell lips from skin.
#pragma once
#include <array>
#include <memory>
#include <optional>
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>
#include <span>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "visemelab/head/head.hpp"
#include "visemelab/head/liner.hpp"
#include "visemelab/synthesis/head_parameters.hpp"

namespace vl::head {

/// The parameters the head knows, in the order of kHeadParameters (head_parameters.hpp).
enum class Param : std::uint8_t {
  JawRotation, JawThrust, MouthWidth, LipProtrusion, LipRounding, LipRetraction, UpperLipRaise,
  LowerLipRaise, LowerLipTuck, LowerLipRoll, CheekHollow, PhiltrumIndent, TongueTipHeight,
  TongueTipAdvance, TongueBodyHeight, TongueBodyAdvance, TongueTipWidth, TongueGroove,
  TongueSidesHeight, TongueRootAdvance, TongueDorsumBunch, VelumOpening, Count
};
inline constexpr std::size_t kParamCount = static_cast<std::size_t>(Param::Count);
std::string_view param_name(Param p);

/// Parts in build order (the mesh holds them as consecutive vertex and triangle ranges).
enum class Part : std::uint8_t { Skin, UpperTeeth, LowerTeeth, UpperGums, LowerGums, Tongue, EyeRight, EyeLeft, Palate, Velum, Pharynx, Count };
inline constexpr std::size_t kPartCount = static_cast<std::size_t>(Part::Count);

/// Where a skin vertex lies along its column (from the cavity pole out to the back pole).
enum class Zone : std::uint8_t { CavityPole, Cavity, InnerLip, Contact, OuterLip, Border, Skin, BackPole, NotSkin };

struct VertexInfo {
  Part part = Part::Skin;
  Zone zone = Zone::NotSkin;
  int ring = -1;       ///< skin ring index (0 = first cavity ring), -1 for poles and other parts
  int column = -1;     ///< skin column 0..columns-1
  float phi = 0.0f;    ///< column angle: 0 = right mouth corner (+x), pi/2 = upper lip midline
};

struct Range { std::uint32_t begin = 0, end = 0; std::uint32_t size() const { return end - begin; } };

/// The skin's ring layout (skin.cpp).
struct SkinLayout {
  int columns = 0;
  int cavity_rings = 0, inner_rings = 0, outer_rings = 0, skin_rings = 0;
  int contact_ring = 0;  ///< ring index of the lip contact loop
  int border_ring = 0;   ///< ring index of the vermilion border
  std::uint32_t ring_vertex(int ring, int column) const {  // vertex index (after the cavity pole)
    return 1u + static_cast<std::uint32_t>(ring * columns + column);
  }
};

/// Fixed geometry the fields and tests need (mm, sculpt base = every parameter 0).
struct Anatomy {
  glm::vec3 jaw_pivot_mm{0.0f, 35.0f, -88.0f};   ///< jaw rotation axis is parallel to x through here
  glm::vec3 mouth_centre_mm{0.0f, 0.0f, 0.0f};  // measured after the build
  std::array<glm::vec3, 2> eye_centre_mm{glm::vec3{-32.0f, 62.0f, -29.0f}, glm::vec3{32.0f, 62.0f, -29.0f}};
  float eye_radius_mm = 12.0f;
  glm::vec3 chin_mm{0.0f}, nose_tip_mm{0.0f}, brow_mm{0.0f};   // measured after the build
  glm::vec3 bounds_min_mm{0.0f}, bounds_max_mm{0.0f};
  // Teeth landmarks (midline incisal edges, labial face).
  glm::vec3 upper_incisal_edge_mm{0.0f, -0.5f, -8.5f};
  glm::vec3 lower_incisal_edge_mm{0.0f, 2.0f, -10.75f};
  glm::vec3 tongue_tip_mm{0.0f, -1.0f, -16.5f};
};

/// A sparse per-vertex term: vertex += value[param] * vector.
struct FieldEntry {
  std::uint8_t param;
  glm::vec3 vector;
};

struct Head::Impl {
  HeadMesh base;      ///< every parameter at 0 (the sculpt)
  HeadMesh neutral;   ///< every parameter at the set's neutral
  std::vector<VertexInfo> info;
  std::array<Range, kPartCount> part_vertices{}, part_triangles{};
  SkinLayout skin;
  Anatomy anatomy;

  // Deformation, computed once: CSR rows of linear terms, then the jaw rotation blend.
  std::vector<std::uint32_t> row_start;   ///< size vertices+1
  std::vector<FieldEntry> entries;
  std::vector<float> jaw_weight;          ///< 0..1 per vertex
  // Lip contact constraint (seed section 4.3: parts must not interpenetrate), set up once by
  // build_lip_contact(): each lower-lip column paired with the upper-lip column at the same x
  // (its mirror image across the mouth), for the columns within 22 mm of the midline. Both are stored as the vertex indices of the rings
  // lip_contact_rings.first .. second-1 (inner lip near the edge, contact, vermilion, border),
  // column after column with lip_contact_stride vertices each.
  std::vector<std::uint32_t> lip_contact_lower, lip_contact_upper;
  std::vector<float> lip_contact_weight;   ///< per column: 1 near the midline, fading to the corners
  std::uint32_t lip_contact_stride = 0;

  // Palate and velum (palate.cpp). The palate's grid: vertex `first` is the front pole, then
  // `rings` rings of `columns` vertices (the first `oral_columns` of each on the oral surface),
  // then the back pole.
  struct PalateGrid { std::uint32_t first = 0; int rings = 0, columns = 0, oral_columns = 0; };
  PalateGrid palate_grid;
  std::vector<glm::vec3> velum_lowered_mm;  ///< per velum vertex: its position at velum_opening 1
  /// The posterior pharyngeal wall's anterior surface on the midline at the palatal plane (the
  /// PPW point of the nasopharyngeal depth PNS-PPW), pharynx.cpp.
  glm::vec3 pharynx_wall_mm{0.0f};
  TriangleSet roof;                         ///< Head::roof_surface(), built once
  /// Tongue collision with the roof (seed section 4.3), built once from `roof` by build_liner()
  /// (tongue_collision.cpp); deform() pulls tongue vertices beyond it back onto it.
  std::optional<Liner> liner;

  std::vector<int> set_to_param;          ///< set parameter index -> Param (as int)
  std::vector<vl::Side> set_side;             ///< set parameter index -> the side it moves (Both, or Left / Right)
  std::vector<double> neutral_values;     ///< set order
  /// Params the set gives per side (<name>_left and <name>_right); none for a symmetric set,
  /// whose per-vertex code is then exactly the symmetric one.
  std::array<bool, kParamCount> sided{};
  bool any_sided = false;
  /// Per vertex: the left value's share in a sided parameter's value there (the midline
  /// compromise, seed section 5): 1 on the head's left (x >= midline_blend_mm), 0 on its right,
  /// a smoothstep in x between (0.5 on the midline). Empty when no parameter is sided.
  std::vector<float> left_share;

  /// Values by Param: `v` (for a sided parameter its left value) and `right` (a sided
  /// parameter's right value; equal to v for the others).
  struct ParamValues {
    std::array<double, kParamCount> v{}, right{};
  };
  /// One frame's values as the per-vertex code uses them: single precision, and the jaw
  /// rotation's cosine and sine.
  struct FrameValues {
    std::array<float, kParamCount> value{}, value_right{};
    float jaw_cos = 1.0f, jaw_sin = 0.0f;
  };
  FrameValues frame_values(const ParamValues& v) const;
  /// Vertex i after its linear terms and the jaw rotation blend (before the lip contact): the
  /// per-vertex code of deform() and of VertexSubset. `Sided` is any_sided, chosen once per
  /// frame by the loops over vertices (as a branch inside, it cost a symmetric deform 25 %).
  template <bool Sided>
  glm::vec3 deformed_vertex_as(std::size_t i, const FrameValues& f) const;
  glm::vec3 deformed_vertex(std::size_t i, const FrameValues& f) const {
    return any_sided ? deformed_vertex_as<true>(i, f) : deformed_vertex_as<false>(i, f);
  }
  /// Lower-lip point p of contact column `col` after the contact clamp, given that column's
  /// lip_contact_stride upper-lip points (already deformed; the clamp never moves them).
  glm::vec3 lip_contact_clamped(glm::vec3 p, const glm::vec3* upper, std::size_t col) const;

  /// A talker's shape (HeadOptions::shape), set up by build_shape() (head.cpp): per vertex the
  /// talker's rest position and the reshape's local linear map, which carries a canonical
  /// displacement over (carried()). Absent for the canonical head.
  struct ShapeMap {
    std::shared_ptr<const HeadShape> shape;
    std::vector<glm::mat3> jacobian;
    TriangleSet roof;   ///< the roof carried over (roof_surface() of a shaped head)
  };
  std::optional<ShapeMap> shape;
  /// rest mesh: base, or base with the shape's positions and their normals.
  HeadMesh rest;
  std::vector<HeadLandmark> landmarks;
  /// Skin vertices of the measured landmarks (measure_landmarks, head.cpp).
  std::uint32_t nose_vertex = 0, chin_vertex = 0, brow_vertex = 0;
  /// Where canonical point p near vertex i goes on the talker: rest + J (p - base) (p itself for
  /// the canonical head).
  glm::vec3 carried(std::size_t i, const glm::vec3& p) const {
    if (!shape) return p;
    return shape->shape->positions_mm[i] + shape->jacobian[i] * (p - base.positions_mm[i]);
  }
  /// The vertex whose map carries the skull's fixed inner points (teeth, palate landmarks).
  std::uint32_t skull_anchor() const { return part_vertices[static_cast<std::size_t>(Part::UpperTeeth)].begin; }
  void build_shape(std::shared_ptr<const HeadShape> s);

  /// Deforms with values indexed by Param (not set order).
  void deform_params(const ParamValues& v, HeadMesh& out) const;
  ParamValues to_params(std::span<const double> set_values) const;
  /// Collects roof (Head::roof_surface) from the sculpt (palate.cpp).
  void build_roof();
  /// The liner over `roof`, its origin inside the mouth (tongue_collision.cpp).
  void build_liner();
  /// Moves every tongue vertex of `positions` that lies beyond the roof onto it; returns how many.
  std::size_t apply_tongue_collision(std::span<glm::vec3> tongue_positions) const;
  /// Pairs the lip columns for apply_lip_contact (after the skin is built).
  void build_lip_contact();
  /// Moves every lower-lip vertex that rose above the upper lip's lower surface (in its
  /// column, at its z) down onto that surface: the lips press instead of passing through.
  void apply_lip_contact(HeadMesh& out) const;
};

/// Head::topology_sha256() of a mesh (shape.cpp).
std::string head_topology_sha256(const HeadMesh& mesh);
/// The named landmarks on the rest mesh (landmarks.cpp), after measure_landmarks (head.cpp)
/// found the nose, chin and brow vertices.
void build_landmarks(Head::Impl& impl);

/// Where the head's liner sits and what it covers (tongue_collision.cpp).
LinerOptions head_liner_options();
/// `liner` (built with head_liner_options) applied to the head's left half, right-half points
/// as their mirror images (tongue_collision.cpp); returns how many moved.
std::size_t correct_mirrored(const Liner& liner, std::span<glm::vec3> points);

/// The signed distance of the sculpted head surface (negative inside), sculpt.cpp.
double head_sdf(const glm::dvec3& p);
/// Outermost crossing of the head surface along the ray from `origin` in direction `dir`.
glm::dvec3 project_to_surface(const glm::dvec3& origin, const glm::dvec3& dir);

/// Recomputes area-weighted vertex normals of `mesh` (positions and indices given): each
/// vertex sums face_normal of its triangles in triangle order, then unit_normal.
void compute_normals(HeadMesh& mesh);
/// Twice the area times the unit normal of triangle (a, b, c): area weighting for free.
inline glm::vec3 face_normal(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) { return glm::cross(b - a, c - a); }
/// The normalised sum (+z for a vertex whose triangles have no area).
inline glm::vec3 unit_normal(const glm::vec3& sum) {
  const float len2 = glm::dot(sum, sum);
  return len2 > 0.0f ? sum / std::sqrt(len2) : glm::vec3(0, 0, 1);
}

template <bool Sided>
inline glm::vec3 Head::Impl::deformed_vertex_as(std::size_t i, const FrameValues& f) const {
  glm::vec3 p = base.positions_mm[i];
  if constexpr (!Sided) {
    for (std::uint32_t k = row_start[i]; k < row_start[i + 1]; ++k) p += f.value[entries[k].param] * entries[k].vector;
  } else {
    // A sided parameter's value here: the two sides' values blended by the vertex's left share
    // (the mechanisms are linear in the value, so this blends the two sides' displacements).
    const float s = left_share[i];
    for (std::uint32_t k = row_start[i]; k < row_start[i + 1]; ++k) {
      const std::uint8_t prm = entries[k].param;
      const float value = sided[prm] ? s * f.value[prm] + (1.0f - s) * f.value_right[prm] : f.value[prm];
      p += value * entries[k].vector;
    }
  }
  if (jaw_weight[i] > 0.0f) {
    // Jaw opening is a rotation about the x-parallel axis through the pivot; positive angles
    // move the chin down and back (rotation from +z towards -y).
    const glm::vec3 pivot = anatomy.jaw_pivot_mm;
    const float y = p.y - pivot.y, z = p.z - pivot.z;
    const glm::vec3 q(p.x, pivot.y + y * f.jaw_cos - z * f.jaw_sin, pivot.z + y * f.jaw_sin + z * f.jaw_cos);
    p += jaw_weight[i] * (q - p);
  }
  return p;
}

}  // namespace vl::head
