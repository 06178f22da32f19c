// vl_head_dump: debug tool for the canonical head. Deforms the head to a phoneme's targets (or
// the neutral), prints landmark and lip measurements, and optionally writes an OBJ. For
// pictures use the real renderer: `visemelab render --text bin --still b -o DIR`.
//
//   vl_head_dump [--set data/parameter_sets/baseline.json] [--phoneme b] [--param jaw_rotation=25]
//                [--obj head.obj]
#include <algorithm>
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

int main(int argc, char** argv) {
  std::string set_path = ParameterSet::bundled_path("baseline").string();
  std::string phoneme, obj;
  std::vector<std::pair<std::string, double>> overrides;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i], v = argv[i + 1];
    if (k == "--set") set_path = v;
    else if (k == "--phoneme") phoneme = v;
    else if (k == "--obj") obj = v;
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
  return 0;
}
