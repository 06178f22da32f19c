// vl_head_dump: debug tool for the canonical head. Deforms the head to a phoneme's targets (or
// the neutral), prints landmark and lip measurements, and optionally writes an OBJ. For
// pictures use the real renderer: `visemelab render --text bin --still b -o DIR`; for what the
// renderer cannot show (the tongue inside the closed mouth) --section writes the mesh's
// section by the plane x = X (default 0: mid-sagittal) as a PPM picture, one colour per part
// (tongue blue, teeth white, gums pink, skin and cavity beige), z to the right, y up, 8 px per
// mm (`oiiotool section.ppm -o section.png` converts it).
//
//   vl_head_dump [--set data/parameter_sets/baseline.json] [--phoneme b] [--param jaw_rotation=25]
//                [--obj head.obj] [--section section.ppm] [--section-x 0]
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "head_impl.hpp"
#include "visemelab/common/phoneme.hpp"

using namespace vl;
using namespace vl::head;

namespace {

/// The segments where mesh's triangles cross the plane x = x0, drawn into a binary PPM of the
/// mouth region (z -95..5 mm to the right, y 35..-40 mm down, 8 px per mm, a 10 mm grid), one
/// colour per part.
void write_section(const Head::Impl& im, const HeadMesh& mesh, double x0, const std::string& path) {
  constexpr int width = 800, height = 600;
  constexpr double scale = 8.0, z_min = -95.0, y_max = 35.0;
  using Rgb = std::array<unsigned char, 3>;
  const Rgb colour[kPartCount] = {{200, 180, 150}, {255, 255, 255}, {230, 230, 230}, {255, 150, 150},
                                  {255, 150, 150}, {70, 70, 255},   {0, 200, 0},     {0, 200, 0}};
  std::vector<Rgb> image(static_cast<std::size_t>(width * height), Rgb{0, 0, 0});
  auto put = [&](double px, double py, Rgb c) {
    const int x = static_cast<int>(px), y = static_cast<int>(py);
    if (x >= 0 && x < width && y >= 0 && y < height) image[static_cast<std::size_t>(y * width + x)] = c;
  };
  for (int g = -90; g <= 0; g += 10)
    for (int y = 0; y < height; ++y) put((g - z_min) * scale, y, Rgb{48, 48, 48});
  for (int g = -40; g <= 30; g += 10)
    for (int x = 0; x < width; ++x) put(x, (y_max - g) * scale, Rgb{48, 48, 48});
  for (std::size_t part = 0; part < kPartCount; ++part) {
    const Range tr = im.part_triangles[part];
    for (std::uint32_t t = tr.begin; t < tr.end; ++t) {
      glm::dvec3 hit[2];
      int n = 0;
      for (int k = 0; k < 3 && n < 2; ++k) {
        const glm::dvec3 a(mesh.positions_mm[mesh.indices[3 * t + k]]), b(mesh.positions_mm[mesh.indices[3 * t + (k + 1) % 3]]);
        if ((a.x < x0) != (b.x < x0)) hit[n++] = a + (b - a) * ((x0 - a.x) / (b.x - a.x));
      }
      if (n < 2) continue;
      const double steps = 2.0 * scale * glm::distance(hit[0], hit[1]) + 1.0;
      for (double s = 0.0; s <= steps; s += 1.0) {
        const glm::dvec3 q = hit[0] + (hit[1] - hit[0]) * (s / steps);
        put((q.z - z_min) * scale, (y_max - q.y) * scale, colour[part]);
      }
    }
  }
  std::ofstream f(path, std::ios::binary);
  f << "P6 " << width << ' ' << height << " 255\n";
  f.write(reinterpret_cast<const char*>(image.data()), static_cast<std::streamsize>(image.size() * 3));
}

}  // namespace

int main(int argc, char** argv) {
  std::string set_path = ParameterSet::bundled_path("baseline").string();
  std::string phoneme, obj, section;
  double section_x = 0.0;
  std::vector<std::pair<std::string, double>> overrides;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i], v = argv[i + 1];
    if (k == "--set") set_path = v;
    else if (k == "--phoneme") phoneme = v;
    else if (k == "--obj") obj = v;
    else if (k == "--section") section = v;
    else if (k == "--section-x") section_x = std::stod(v);
    else if (k == "--param") {
      const auto eq = v.find('=');
      overrides.emplace_back(v.substr(0, eq), std::stod(v.substr(eq + 1)));
    }
  }
  const ParameterSet set = ParameterSet::load(set_path);
  const Head head(set);
  std::vector<double> values = head.impl().neutral_values;
  if (!phoneme.empty()) {
    const Phoneme ph = phoneme_from_arpabet(phoneme).value();
    for (std::size_t k = 0; k < set.parameter_count(); ++k) values[k] = set.definition(ph, k).target;
  }
  for (const auto& [name, value] : overrides) values[set.index_of(name).value()] = value;
  HeadMesh mesh = head.neutral();
  head.deform(values, mesh);
  const auto& im = head.impl();
  std::printf("vertices %zu triangles %zu\n", mesh.positions_mm.size(), mesh.triangle_count());
  for (std::size_t p = 0; p < kPartCount; ++p)
    std::printf("  part %zu: vertices %u triangles %u\n", p, im.part_vertices[p].size(), im.part_triangles[p].size());
  auto pr = [](const char* n, glm::vec3 v) { std::printf("%s (%.1f %.1f %.1f)\n", n, v.x, v.y, v.z); };
  pr("mouth_centre", head.mouth_centre_mm());
  pr("eye_right", head.eye_centre_mm(true));
  pr("chin", head.chin_mm());
  pr("nose_tip", head.nose_tip_mm());
  pr("brow", head.brow_mm());
  pr("bounds_min", head.bounds_min_mm());
  pr("bounds_max", head.bounds_max_mm());
  // Midline lip measurements.
  const int col_up = im.skin.columns / 4, col_lo = 3 * im.skin.columns / 4;
  auto at = [&](int ring, int col) { return mesh.positions_mm[im.skin.ring_vertex(ring, col)]; };
  const glm::vec3 cu = at(im.skin.contact_ring, col_up), cl = at(im.skin.contact_ring, col_lo);
  std::printf("contact upper (%.2f %.2f %.2f) lower (%.2f %.2f %.2f) gap %.2f\n", cu.x, cu.y, cu.z, cl.x, cl.y, cl.z, cu.y - cl.y);
  const glm::vec3 bu = at(im.skin.border_ring, col_up), bl = at(im.skin.border_ring, col_lo);
  std::printf("border upper (%.2f %.2f %.2f) lower (%.2f %.2f %.2f)\n", bu.x, bu.y, bu.z, bl.x, bl.y, bl.z);
  for (int col : {col_up, col_lo, col_up + 3}) {
    std::printf("column %d:", col);
    for (int r = im.skin.contact_ring - 4; r <= im.skin.border_ring + 2; ++r) {
      const glm::vec3 q = at(r, col);
      std::printf(" [%d](%.1f %.2f %.2f)", r - im.skin.contact_ring, q.x, q.y, q.z);
    }
    std::printf("\n");
  }
  const glm::vec3 corner = at(im.skin.contact_ring, 0);
  std::printf("corner (%.2f %.2f %.2f)\n", corner.x, corner.y, corner.z);
  for (Part part : {Part::UpperTeeth, Part::LowerTeeth, Part::Tongue}) {
    glm::vec3 mn(1e9f), mx(-1e9f);
    for (std::uint32_t i = im.part_vertices[static_cast<std::size_t>(part)].begin; i < im.part_vertices[static_cast<std::size_t>(part)].end; ++i) {
      mn = glm::min(mn, mesh.positions_mm[i]);
      mx = glm::max(mx, mesh.positions_mm[i]);
    }
    std::printf("part %d bbox (%.1f %.1f %.1f)..(%.1f %.1f %.1f)\n", static_cast<int>(part), mn.x, mn.y, mn.z, mx.x, mx.y, mx.z);
  }
  if (!obj.empty()) {
    std::ofstream f(obj);
    for (const auto& p : mesh.positions_mm) f << "v " << p.x << ' ' << p.y << ' ' << p.z << '\n';
    for (std::size_t t = 0; t < mesh.indices.size(); t += 3)
      f << "f " << mesh.indices[t] + 1 << ' ' << mesh.indices[t + 1] + 1 << ' ' << mesh.indices[t + 2] + 1 << '\n';
  }
  if (!section.empty()) write_section(im, mesh, section_x, section);
  return 0;
}
