// Tongue data readers and their registration to the head (tongue_data.hpp).
#include "visemelab/training/tongue_data.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <sstream>

#include <Eigen/Geometry>
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <glm/geometric.hpp>

#include "visemelab/common/csv.hpp"
#include "visemelab/common/error.hpp"
#include "visemelab/common/sha256.hpp"

namespace vl::training {
namespace fs = std::filesystem;
namespace {

// Plausibility bounds (docs/formats.md §9, "Registration checks"). Traced images are upright to
// within a few degrees (the head rests in a holder); 180 degrees is two landmarks swapped.
constexpr double kMaxContourRotation_deg = 30.0, kWarnContourRotation_deg = 10.0;
// Data said to be in millimetres whose landmarks call for another scale are in other units
// (10: centimetres) or registered to the wrong points.
constexpr double kMinMmScale = 0.8, kMaxMmScale = 1.25, kWarnMmScale = 0.05;
// Landmarks are located to about a millimetre; 3 mm of residual means one is misplaced or misnamed.
constexpr double kMaxLandmarkRms_mm = 3.0, kWarnLandmarkRms_mm = 1.0;
// A phoneme's tongue is at most ~15 mm from the neutral one anywhere (the bundled sets' targets:
// docs/formats.md §4); a median point farther than this is not on a tongue.
constexpr double kMaxMedianDistance_mm = 15.0;
// The data's extent (bounding-box diagonal over all phonemes) against the neutral tongue's.
constexpr double kMinExtentRatio = 0.25, kMaxExtentRatio = 2.0;

struct LandmarkRow {
  std::string name;
  glm::dvec3 data{0.0};  ///< the file's (x, y[, z])
  int line = 0;
};

std::vector<LandmarkRow> read_landmarks(const fs::path& path, bool planar, const std::vector<NamedLandmark>& known) {
  const CsvTable t = read_csv(path);
  const std::vector<std::string> cols = planar ? std::vector<std::string>{"name", "x", "y"}
                                               : std::vector<std::string>{"name", "x", "y", "z"};
  t.require_columns(cols);
  std::vector<LandmarkRow> out;
  std::set<std::string> seen;
  for (const CsvRow& row : t.rows) {
    LandmarkRow l;
    l.line = row.line;
    l.name = t.text(row, "name");
    const auto k = std::find_if(known.begin(), known.end(), [&](const NamedLandmark& n) { return n.name == l.name; });
    const SourceLocation at{path.string(), row.line};
    if (k == known.end()) {
      std::string names;
      for (const NamedLandmark& n : known)
        if (!planar || n.midline) names += (names.empty() ? "" : ", ") + n.name;
      throw InputError(at, "unknown landmark '" + l.name + "' (known: " + names + ")");
    }
    if (planar && !k->midline) throw InputError(at, "landmark '" + l.name + "' is not on the mid-sagittal plane; a contour cannot use it");
    if (!seen.insert(l.name).second) throw InputError(at, "landmark '" + l.name + "' is given twice");
    l.data = glm::dvec3(t.number(row, "x"), t.number(row, "y"), planar ? 0.0 : t.number(row, "z"));
    out.push_back(l);
  }
  const std::size_t need = planar ? 2 : 3;
  if (out.size() < need)
    throw InputError(path.string(), "has " + std::to_string(out.size()) + " landmarks; " + (planar ? "a contour" : "a cloud") +
                                        " needs at least " + std::to_string(need));
  return out;
}

/// Fits head = s R data + t to the landmarks. Planar: the contour plane's 2-D similarity, `data`
/// (u, v, 0) mapped to the head's (z, y).
DataRegistration fit_registration(const fs::path& path, const std::vector<LandmarkRow>& rows, const std::vector<NamedLandmark>& known,
                                  bool planar) {
  const Eigen::Index n = static_cast<Eigen::Index>(rows.size()), dim = planar ? 2 : 3;
  Eigen::MatrixXd src(dim, n), dst(dim, n);
  DataRegistration r;
  r.from_landmarks = true;
  r.landmarks_file = path.string();
  r.landmarks_sha256 = sha256_file(path);
  for (Eigen::Index i = 0; i < n; ++i) {
    const LandmarkRow& l = rows[static_cast<std::size_t>(i)];
    const glm::dvec3 h = std::find_if(known.begin(), known.end(), [&](const NamedLandmark& k) { return k.name == l.name; })->head_mm;
    r.landmarks.push_back(l.name);
    if (planar) {
      src.col(i) << l.data.x, l.data.y;
      dst.col(i) << h.z, h.y;
    } else {
      src.col(i) << l.data.x, l.data.y, l.data.z;
      dst.col(i) << h.x, h.y, h.z;
    }
  }
  const Eigen::MatrixXd T = Eigen::umeyama(src, dst, true);
  const Eigen::MatrixXd A = T.topLeftCorner(dim, dim);
  r.scale = std::pow(std::abs(A.determinant()), 1.0 / static_cast<double>(dim));
  if (!(r.scale > 0.0) || !std::isfinite(r.scale)) throw InputError(path.string(), "the landmarks coincide: no transform can be fitted");
  const Eigen::MatrixXd R = A / r.scale;
  if (planar) {
    r.rotation_deg = std::atan2(R(1, 0), R(0, 0)) * 180.0 / std::numbers::pi;
    // data (u, v, 0) -> head (0, y, z) with [z; y] = s R [u; v] + t: glm is column-major.
    r.rotation = glm::dmat3(0.0);
    r.rotation[0] = glm::dvec3(0.0, R(1, 0), R(0, 0));  // from data x (u)
    r.rotation[1] = glm::dvec3(0.0, R(1, 1), R(0, 1));  // from data y (v)
    r.rotation[2] = glm::dvec3(1.0, 0.0, 0.0);          // the data's (absent) third axis -> head x
    r.translation_mm = glm::dvec3(0.0, T(1, 2), T(0, 2));
  } else {
    r.rotation_deg = std::acos(std::clamp((R.trace() - 1.0) / 2.0, -1.0, 1.0)) * 180.0 / std::numbers::pi;
    for (int c = 0; c < 3; ++c) r.rotation[c] = glm::dvec3(R(0, c), R(1, c), R(2, c));
    r.translation_mm = glm::dvec3(T(0, 3), T(1, 3), T(2, 3));
  }
  double sum = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) sum += (A * src.col(i) + T.topRightCorner(dim, 1) - dst.col(i)).squaredNorm();
  r.landmark_rms_mm = std::sqrt(sum / static_cast<double>(n));
  return r;
}

/// The registration checks on the transform itself.
void check_transform(const fs::path& path, DataRegistration& r, bool planar, bool data_in_mm) {
  const std::string where = "landmark transform (" + path.string() + ")";
  if (r.landmark_rms_mm > kMaxLandmarkRms_mm)
    throw InputError(path.string(), "the landmarks disagree with the head's by " + format_fixed(r.landmark_rms_mm, 1) +
                                        " mm RMS after the best similarity transform: is a landmark misplaced, misnamed or swapped?");
  if (r.landmark_rms_mm > kWarnLandmarkRms_mm) r.warnings.push_back(where + ": landmark residual " + format_fixed(r.landmark_rms_mm, 2) + " mm RMS");
  if (planar && std::abs(r.rotation_deg) > kMaxContourRotation_deg)
    throw InputError(path.string(), "the landmark transform rotates the contours by " + format_fixed(std::abs(r.rotation_deg), 0) +
                                        " degrees (an upright image needs at most " + format_fixed(kMaxContourRotation_deg, 0) +
                                        "): are two landmarks swapped?");
  if (planar && std::abs(r.rotation_deg) > kWarnContourRotation_deg)
    r.warnings.push_back(where + ": rotates the contours by " + format_fixed(r.rotation_deg, 1) + " degrees");
  if (data_in_mm && (r.scale < kMinMmScale || r.scale > kMaxMmScale))
    throw InputError(path.string(), "the landmark transform scales the data by " + format_fixed(r.scale, 2) +
                                        " (head mm per data unit) but they are said to be in millimetres: are they in " +
                                        (r.scale > 1.0 ? "centimetres" : "another unit") + ", or is a landmark wrong?");
  if (data_in_mm && std::abs(r.scale - 1.0) > kWarnMmScale) r.warnings.push_back(where + ": scales the data by " + format_fixed(r.scale, 3));
}

std::vector<glm::dvec3> neutral_tongue(const head::Head& head) {
  const std::span<const std::uint32_t> tri = head.tongue_triangle_indices();
  std::set<std::uint32_t> ids(tri.begin(), tri.end());
  std::vector<glm::dvec3> out;
  for (std::uint32_t i : ids) out.emplace_back(head.neutral().positions_mm[i]);
  return out;
}

double bbox_diagonal(const std::vector<glm::dvec3>& p) {
  glm::dvec3 lo(1e300), hi(-1e300);
  for (const glm::dvec3& q : p) {
    lo = glm::min(lo, q);
    hi = glm::max(hi, q);
  }
  return p.empty() ? 0.0 : glm::length(hi - lo);
}

/// The registration checks on where the data land: their extent against the tongue's, and each
/// phoneme's median distance from the neutral tongue.
void check_placement(const TongueData& d, const head::Head& head, const std::string& source) {
  const std::vector<glm::dvec3> tongue = neutral_tongue(head);
  std::vector<glm::dvec3> all;
  for (const TongueObservation& o : d.observations) all.insert(all.end(), o.points_mm.begin(), o.points_mm.end());
  const double ratio = bbox_diagonal(all) / bbox_diagonal(tongue);
  if (ratio < kMinExtentRatio || ratio > kMaxExtentRatio)
    throw InputError(source, "the points span " + format_fixed(bbox_diagonal(all), 1) + " mm (bounding-box diagonal), the head's tongue " +
                                 format_fixed(bbox_diagonal(tongue), 1) + " mm: " +
                                 (ratio < 1.0 ? "are they in centimetres, or" : "are they in another unit, or") +
                                 " registered wrongly?");
  for (const TongueObservation& o : d.observations) {
    std::vector<double> dist;
    for (const glm::dvec3& q : o.points_mm) {
      double best = 1e300;
      for (const glm::dvec3& t : tongue) best = std::min(best, glm::dot(q - t, q - t));
      dist.push_back(std::sqrt(best));
    }
    std::nth_element(dist.begin(), dist.begin() + static_cast<std::ptrdiff_t>(dist.size() / 2), dist.end());
    const double median = dist[dist.size() / 2];
    if (median > kMaxMedianDistance_mm)
      throw InputError(o.source, "the points of /" + std::string(arpabet(o.phoneme)) + "/ lie a median " + format_fixed(median, 1) +
                                     " mm from the head's neutral tongue (a tongue moves at most ~" + format_fixed(kMaxMedianDistance_mm, 0) +
                                     " mm): are they in the head's frame, or is the registration wrong?");
  }
}

void register_points(TongueData& d) {
  for (TongueObservation& o : d.observations)
    for (glm::dvec3& p : o.points_mm) p = d.registration.apply(p);
}

}  // namespace

std::vector<NamedLandmark> anatomical_landmarks(const head::Head& head) {
  double vault_along = 0.0, vault_y = -1e300;
  for (int k = 0; k <= 100; ++k) {
    const double y = head.palate_point_mm(k / 100.0, 0.0).y;
    if (y > vault_y) vault_y = y, vault_along = k / 100.0;
  }
  return {
      {"upper_incisor_edge", glm::dvec3(head.upper_incisor_edge_mm()), true, "midline point of the upper central incisors' incisal edges"},
      {"palate_front", glm::dvec3(head.palate_point_mm(0.0, 0.0)), true, "midline of the palate just behind the upper central incisors, at the gum line"},
      {"palate_vault", glm::dvec3(head.palate_point_mm(vault_along, 0.0)), true, "highest midline point of the hard palate's oral surface"},
      {"palate_junction", glm::dvec3(head.palate_point_mm(1.0, 0.0)), true, "hard/soft palate junction on the midline (posterior nasal spine, oral side)"},
      {"upper_molar_left", glm::dvec3(head.upper_first_molar_mm(true)), false, "centre of the occlusal surface of the upper first molar, the talker's left"},
      {"upper_molar_right", glm::dvec3(head.upper_first_molar_mm(false)), false, "centre of the occlusal surface of the upper first molar, the talker's right"},
  };
}

nlohmann::ordered_json DataRegistration::to_json() const {
  nlohmann::ordered_json j;
  j["from_landmarks"] = from_landmarks;
  if (from_landmarks) {
    j["landmarks_file"] = landmarks_file;
    j["landmarks_sha256"] = landmarks_sha256;
    j["landmarks"] = landmarks;
  }
  j["scale"] = scale;
  j["rotation_deg"] = rotation_deg;
  j["rotation"] = {{rotation[0].x, rotation[1].x, rotation[2].x}, {rotation[0].y, rotation[1].y, rotation[2].y},
                   {rotation[0].z, rotation[1].z, rotation[2].z}};
  j["translation_mm"] = {translation_mm.x, translation_mm.y, translation_mm.z};
  j["landmark_rms_mm"] = landmark_rms_mm;
  j["warnings"] = warnings;
  return j;
}

TongueData read_contours(const fs::path& csv, const head::Head& head, const std::optional<fs::path>& landmarks) {
  const CsvTable t = read_csv(csv);
  const bool pixels = t.column("x_px").has_value() || t.column("y_px").has_value();
  const std::string xc = pixels ? "x_px" : "x_mm", yc = pixels ? "y_px" : "y_mm";
  t.require_columns({"phoneme", "point", xc, yc});
  if (pixels && !landmarks)
    throw InputError(csv.string(), "has pixel columns (x_px, y_px): give --landmarks with at least two named points in the image");
  TongueData d;
  d.files.push_back(csv);
  std::map<Phoneme, std::size_t> slot;
  std::map<Phoneme, std::set<long long>> points;
  for (const CsvRow& row : t.rows) {
    const SourceLocation at{csv.string(), row.line};
    const std::string& name = t.text(row, "phoneme");
    const auto ph = phoneme_from_arpabet(name);
    if (!ph) throw InputError(at, "column 'phoneme': '" + name + "' is not an ARPAbet phoneme");
    const long long point = t.integer(row, "point");
    if (!points[*ph].insert(point).second)
      throw InputError(at, "point " + std::to_string(point) + " of /" + std::string(arpabet(*ph)) + "/ is given twice");
    const double x = t.number(row, xc), y = t.number(row, yc);
    auto [it, fresh] = slot.try_emplace(*ph, d.observations.size());
    if (fresh) d.observations.push_back({*ph, {}, csv.string() + " /" + std::string(arpabet(*ph)) + "/"});
    // In the plane: forward, up. Pixel rows run down the image, so they are turned up here and
    // the landmark transform needs no reflection.
    const double u = x, v = pixels ? -y : y;
    if (landmarks) d.observations[it->second].points_mm.emplace_back(u, v, 0.0);  // registered below
    else d.observations[it->second].points_mm.emplace_back(0.0, v, u);
  }
  if (d.observations.empty()) throw InputError(csv.string(), "has no contour points");
  if (landmarks) {
    const std::vector<NamedLandmark> known = anatomical_landmarks(head);
    std::vector<LandmarkRow> rows = read_landmarks(*landmarks, true, known);
    if (pixels)
      for (LandmarkRow& l : rows) l.data.y = -l.data.y;
    d.registration = fit_registration(*landmarks, rows, known, true);
    check_transform(*landmarks, d.registration, true, !pixels);
    register_points(d);
    d.files.push_back(*landmarks);
  }
  check_placement(d, head, csv.string());
  return d;
}

TongueData read_surfaces(const fs::path& dir, const head::Head& head, const std::optional<fs::path>& landmarks) {
  if (!fs::is_directory(dir)) throw InputError(dir.string(), "is not a folder of point clouds (<phoneme>.ply or .obj)");
  std::vector<fs::path> files;
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    std::string ext = e.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (e.is_regular_file() && (ext == ".ply" || ext == ".obj")) files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) throw InputError(dir.string(), "holds no point cloud (<phoneme>.ply or <phoneme>.obj)");
  TongueData d;
  std::set<Phoneme> seen;
  for (const fs::path& f : files) {
    const auto ph = phoneme_from_arpabet(f.stem().string());
    if (!ph) throw InputError(f.string(), "the file name '" + f.stem().string() + "' is not an ARPAbet phoneme");
    if (!seen.insert(*ph).second) throw InputError(f.string(), "/" + std::string(arpabet(*ph)) + "/ has a second cloud in " + dir.string());
    OpenMesh::PolyMesh_ArrayKernelT<> mesh;
    if (!OpenMesh::IO::read_mesh(mesh, f.string())) throw InputError(f.string(), "OpenMesh cannot read it as PLY or OBJ");
    TongueObservation o{*ph, {}, f.string()};
    for (const auto& v : mesh.vertices()) {
      const auto p = mesh.point(v);
      const glm::dvec3 q(p[0], p[1], p[2]);
      if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z)) throw InputError(f.string(), "has a vertex that is not finite");
      o.points_mm.push_back(q);
    }
    if (o.points_mm.empty()) throw InputError(f.string(), "has no vertices");
    d.observations.push_back(std::move(o));
    d.files.push_back(f);
  }
  if (landmarks) {
    const std::vector<NamedLandmark> known = anatomical_landmarks(head);
    d.registration = fit_registration(*landmarks, read_landmarks(*landmarks, false, known), known, false);
    check_transform(*landmarks, d.registration, false, true);
    register_points(d);
    d.files.push_back(*landmarks);
  }
  check_placement(d, head, dir.string());
  return d;
}

}  // namespace vl::training
