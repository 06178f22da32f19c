// Generated marker takes with a known answer (see synthetic_markers.hpp).
#include "visemelab/training/synthetic_markers.hpp"

#include <algorithm>
#include <string>

#include <Eigen/Geometry>

#include "visemelab/common/random.hpp"
#include "visemelab/training/marker_fit.hpp"

namespace vl::training {

namespace {

// Front-facing skin or lip vertex nearest to a point (marker placement like Figure 16).
std::uint32_t nearest_front_vertex(const head::HeadMesh& mesh, const Eigen::Vector3d& p) {
  std::uint32_t best = 0;
  double best_d = 1e30;
  for (std::uint32_t v = 0; v < mesh.positions_mm.size(); ++v) {
    const auto m = mesh.materials[v];
    if ((m != head::Material::Skin && m != head::Material::Lips) || mesh.normals[v].z < 0.3f) continue;
    const Eigen::Vector3d q(mesh.positions_mm[v].x, mesh.positions_mm[v].y, mesh.positions_mm[v].z);
    if ((q - p).norm() < best_d) {
      best_d = (q - p).norm();
      best = v;
    }
  }
  return best;
}

}  // namespace

SyntheticMarkerTake synthetic_marker_take(const head::Head& head, const ParameterSet& set, std::size_t frames, double noise_mm,
                                          std::uint64_t seed, MarkerLayout layout) {
  SyntheticMarkerTake take;
  MarkerPoints& points = take.points;
  MarkerRecording& rec = take.recording;
  const std::vector<Eigen::Vector3d> reference_model{{0, 130, 0}, {45, 110, -60}, {-45, 110, -60}, {0, 100, -110}};
  const head::HeadMesh& n = head.neutral();
  std::vector<std::pair<std::string, Eigen::Vector3d>> face{
      {"lip_upper", {0, 9, 6}},      {"lip_lower", {0, -9, 6}},     {"corner_r", {26, 0, 0}},     {"corner_l", {-26, 0, 0}},
      {"lip_upper_r", {12, 8, 4}},   {"lip_upper_l", {-12, 8, 4}},  {"lip_lower_r", {12, -8, 4}}, {"lip_lower_l", {-12, -8, 4}},
      {"chin", {0, -42, 2}},         {"chin_r", {20, -38, -5}},     {"chin_l", {-20, -38, -5}},   {"cheek_r", {38, 8, -5}},
      {"cheek_l", {-38, 8, -5}},     {"philtrum", {0, 17, 10}},     {"jaw_r", {42, -25, -20}},    {"jaw_l", {-42, -25, -20}},
      {"nose_r", {12, 25, 8}}};
  if (layout == MarkerLayout::BothSides)
    for (const double side : {1.0, -1.0}) {
      const std::string tag = side > 0 ? "_r" : "_l";
      for (const auto& [name, p] : std::vector<std::pair<std::string, Eigen::Vector3d>>{
               {"lip_upper_in", {6, 9, 5.5}}, {"lip_upper_out", {19, 6, 2}}, {"lip_lower_in", {6, -9, 5.5}},
               {"lip_lower_out", {19, -6, 2}}, {"cheek_low", {30, -12, -3}}, {"chin_in", {9, -30, 2}}})
        face.push_back({name + tag, Eigen::Vector3d(side * p.x(), p.y(), p.z())});
    }
  for (const auto& [name, p] : face) {
    MarkerPoint mp;
    mp.marker = name;
    mp.vertex = nearest_front_vertex(n, p);
    mp.normal_offset_mm = name.rfind("chin", 0) == 0 ? 4.0 : 3.0;
    points.points.push_back(mp);
  }
  MarkerPoint brow;  // read, not used (the seed's eyebrow markers)
  brow.marker = "brow";
  brow.vertex = nearest_front_vertex(n, {25, 70, 5});
  brow.fit = false;
  points.points.push_back(brow);
  for (int i = 0; i < 4; ++i) {
    MarkerPoint r;
    r.marker = "head_" + std::to_string(i);
    r.reference = true;
    points.points.push_back(r);
  }
  points.source = "points.json";

  // The same take with every standard library and compiler: vl::SeededRandom, and the draws of
  // a vector taken one statement after another (the order in which function arguments are
  // evaluated is unspecified, so Vector3d(u(), u(), u()) could differ between compilers).
  SeededRandom rng(seed);
  auto u = [&rng] { return rng.uniform(-1.0, 1.0); };
  auto u3 = [&u] {
    const double x = u(), y = u(), z = u();  // a declarator list is evaluated in order
    return Eigen::Vector3d(x, y, z);
  };
  auto g3 = [&rng] {
    const double x = rng.normal(), y = rng.normal(), z = rng.normal();
    return Eigen::Vector3d(x, y, z);
  };
  const Eigen::Matrix3d R0 = Eigen::AngleAxisd(0.4, Eigen::Vector3d(0.2, 1.0, -0.3).normalized()).toRotationMatrix();
  const Eigen::Vector3d t0(150.0, -80.0, 900.0);
  const double s0 = take.recording_scale;
  std::vector<double> values;
  for (const auto& p : set.parameters()) values.push_back(p.neutral);
  // The face's parameters walk: every one but the tongue's and the velum's (for the baseline
  // set its first 12; for a set given per side each side on its own: an asymmetric talker).
  std::vector<std::size_t> walking;
  for (std::size_t k = 0; k < set.parameter_count(); ++k) {
    const std::string& name = set.parameters()[k].name;
    if (name.rfind("tongue_", 0) != 0 && name != "velum_opening") walking.push_back(k);
  }
  rec.source = "markers.csv";
  for (const auto& mp : points.points) rec.markers.push_back(mp.marker);
  head::HeadMesh mesh = n;
  for (std::size_t f = 0; f < frames; ++f) {
    if (f > 0)
      for (std::size_t k : walking) {
        const auto& s = set.parameters()[k];
        values[k] = std::clamp(values[k] + 0.08 * s.range() * u(), s.min, s.max);
      }
    take.truth.push_back(values);
    head.deform(values, mesh);
    auto model = marker_positions(mesh, points.points);
    for (std::size_t r = 0; r < 4; ++r) model[points.points.size() - 4 + r] = reference_model[r];
    const double angle = f == 0 ? 0.0 : 0.08 * u();
    const Eigen::Vector3d axis = u3().normalized();
    const Eigen::Matrix3d Rh = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
    const Eigen::Vector3d th = f == 0 ? Eigen::Vector3d::Zero() : Eigen::Vector3d(10 * u3());
    std::vector<std::optional<Eigen::Vector3d>> frame;
    for (const auto& x : model) frame.emplace_back(s0 * (R0 * (Rh * x + th)) + t0 + noise_mm * g3());
    rec.time_s.push_back(static_cast<double>(f) / 30.0);
    rec.first_line.push_back(static_cast<int>(2 + f * points.points.size()));
    rec.positions_mm.push_back(frame);
  }
  return take;
}

}  // namespace vl::training
