// vl_head_dump: debug tool for the canonical head. Deforms the head to a phoneme's targets (or
// the neutral), prints landmark measurements, and optionally writes an OBJ and a shaded preview
// PNG from a tiny software z-buffer (independent of the OpenGL renderer).
//
//   vl_head_dump [--set data/parameter_sets/baseline.json] [--phoneme b] [--param jaw_rotation=25]
//                [--obj head.obj] [--png head.png] [--view front|side|three|mouth] [--size 600]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include <OpenImageIO/imageio.h>
#include <glm/geometric.hpp>

#include "head_impl.hpp"
#include "visemelab/common/phoneme.hpp"

using namespace vl;
using namespace vl::head;

namespace {

glm::vec3 colour(Material m) {
  switch (m) {
    case Material::Skin: return {0.85f, 0.68f, 0.58f};
    case Material::Lips: return {0.72f, 0.36f, 0.38f};
    case Material::Teeth: return {0.95f, 0.94f, 0.88f};
    case Material::Tongue: return {0.80f, 0.40f, 0.45f};
    case Material::Cavity: return {0.12f, 0.04f, 0.05f};
    case Material::EyeWhite: return {0.95f, 0.95f, 0.95f};
    case Material::Iris: return {0.30f, 0.45f, 0.65f};
    case Material::Pupil: return {0.03f, 0.03f, 0.03f};
    default: return {0.8f, 0.5f, 0.5f};
  }
}

void write_png(const HeadMesh& m, const std::string& path, const std::string& view, int size) {
  // Orthographic view: rotate the head about y, then frame.
  float yaw = 0.0f;
  glm::vec3 lo(-95, -125, 0), hi(95, 195, 0);
  if (view == "side") { yaw = 1.5708f; lo.x = -60; hi.x = 210; }
  if (view == "three") { yaw = 0.6f; lo.x = -100; hi.x = 150; }
  if (view == "mouth") { lo = {-40, -35, 0}; hi = {40, 35, 0}; }
  if (view == "face") { lo = {-75, -60, 0}; hi = {75, 100, 0}; }
  const float cy = std::cos(yaw), sy = std::sin(yaw);
  auto xf = [&](glm::vec3 p) { return glm::vec3(p.x * cy - p.z * sy, p.y, p.x * sy + p.z * cy); };
  const int w = size, h = static_cast<int>(size * (hi.y - lo.y) / (hi.x - lo.x));
  std::vector<float> depth(static_cast<std::size_t>(w * h), -1e9f);
  std::vector<float> img(static_cast<std::size_t>(w * h * 3), 0.82f);
  const glm::vec3 light = glm::normalize(glm::vec3(-0.4f, 0.5f, 1.0f));
  std::vector<glm::vec3> sp(m.positions_mm.size());
  for (std::size_t i = 0; i < sp.size(); ++i) {
    const glm::vec3 q = xf(m.positions_mm[i]);
    sp[i] = {(q.x - lo.x) / (hi.x - lo.x) * w, (hi.y - q.y) / (hi.y - lo.y) * h, q.z};
  }
  for (std::size_t t = 0; t < m.indices.size(); t += 3) {
    const std::uint32_t ia = m.indices[t], ib = m.indices[t + 1], ic = m.indices[t + 2];
    const glm::vec3 a = sp[ia], b = sp[ib], c = sp[ic];
    const float area = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    if (area >= 0.0f) continue;  // back-facing (screen y points down, so CCW shows negative)
    const int x0 = std::max(0, static_cast<int>(std::floor(std::min({a.x, b.x, c.x}))));
    const int x1 = std::min(w - 1, static_cast<int>(std::ceil(std::max({a.x, b.x, c.x}))));
    const int y0 = std::max(0, static_cast<int>(std::floor(std::min({a.y, b.y, c.y}))));
    const int y1 = std::min(h - 1, static_cast<int>(std::ceil(std::max({a.y, b.y, c.y}))));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const float px = x + 0.5f, py = y + 0.5f;
        const float wa = ((b.x - px) * (c.y - py) - (b.y - py) * (c.x - px)) / area;
        const float wb = ((c.x - px) * (a.y - py) - (c.y - py) * (a.x - px)) / area;
        const float wc = 1.0f - wa - wb;
        if (wa < 0 || wb < 0 || wc < 0) continue;
        const float z = wa * a.z + wb * b.z + wc * c.z;
        float& d = depth[static_cast<std::size_t>(y * w + x)];
        if (z <= d) continue;
        d = z;
        const glm::vec3 n = glm::normalize(xf(wa * m.normals[ia] + wb * m.normals[ib] + wc * m.normals[ic]));
        const glm::vec3 col = wa * colour(m.materials[ia]) + wb * colour(m.materials[ib]) + wc * colour(m.materials[ic]);
        const float shade = 0.25f + 0.75f * std::max(0.0f, glm::dot(n, light));
        for (int k = 0; k < 3; ++k) img[static_cast<std::size_t>((y * w + x) * 3 + k)] = col[k] * shade;
      }
  }
  auto out = OIIO::ImageOutput::create(path);
  OIIO::ImageSpec spec(w, h, 3, OIIO::TypeDesc::UINT8);
  out->open(path, spec);
  out->write_image(OIIO::TypeDesc::FLOAT, img.data());
  out->close();
}

}  // namespace

int main(int argc, char** argv) {
  std::string set_path = ParameterSet::bundled_path("baseline").string();
  std::string phoneme, obj, png, view = "front";
  std::vector<std::pair<std::string, double>> overrides;
  int size = 600;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i], v = argv[i + 1];
    if (k == "--set") set_path = v;
    else if (k == "--phoneme") phoneme = v;
    else if (k == "--obj") obj = v;
    else if (k == "--png") png = v;
    else if (k == "--view") view = v;
    else if (k == "--size") size = std::stoi(v);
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
  if (!png.empty()) write_png(mesh, png, view, size);
  return 0;
}
