// Stage-1 inputs: measured marker positions (MARKERS.csv) and where each marker sits on the
// canonical head (POINTS.json). Formats pinned in docs/formats.md.
//
// MARKERS.csv: header "time_s,marker,x_mm,y_mm,z_mm", one row per marker per frame; the rows of
// a frame share its time_s and frames come in increasing time. A marker may be missing from a
// frame (dropout); each reference marker must be present in every frame.
//
// POINTS.json:
//   { "format": "visemelab.marker-points.v1",
//     "markers": {
//       "chin":     {"vertex": 812, "normal_offset_mm": 4.0},
//       "lip_top":  {"triangle": 1301, "barycentric": [0.2, 0.3, 0.5], "normal_offset_mm": 3.0},
//       "brow_l":   {"vertex": 40, "normal_offset_mm": 3.0, "fit": false},
//       "head_1":   {"reference": true} } }
// A marker is a head-mesh vertex, or a point of a triangle (barycentric weights >= 0, sum 1),
// moved off the skin along the (interpolated) vertex normal by normal_offset_mm (the seed: 3-4 mm
// of LED thickness). "reference": true markers remove head motion (rigid per frame); they need
// no mesh location. "fit": false markers are read but not used (the seed's eyebrow markers).
//
//   auto rec = vl::training::read_markers_csv("take1.csv");
//   auto pts = vl::training::read_marker_points("points.json");
#pragma once
#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace vl::training {

struct MarkerRecording {
  std::string source;
  std::vector<std::string> markers;  ///< in order of first appearance
  std::vector<double> time_s;        ///< per frame
  std::vector<int> first_line;       ///< CSV line of each frame's first row (for messages)
  /// [frame][marker]; nullopt where the marker is missing from the frame.
  std::vector<std::vector<std::optional<Eigen::Vector3d>>> positions_mm;
  std::optional<std::size_t> index_of(const std::string& marker) const;
};

MarkerRecording read_markers_csv(const std::filesystem::path& path);
MarkerRecording parse_markers_csv(const std::string& text, const std::string& source);
void write_markers_csv(const std::filesystem::path& path, const MarkerRecording& rec);  ///< atomically

struct MarkerPoint {
  std::string marker;
  std::optional<std::uint32_t> vertex;
  std::optional<std::uint32_t> triangle;
  std::array<double, 3> barycentric{1.0, 0.0, 0.0};
  double normal_offset_mm = 0.0;
  bool reference = false;
  bool fit = true;
  bool has_location() const { return vertex.has_value() || triangle.has_value(); }
};

struct MarkerPoints {
  std::string source;
  std::vector<MarkerPoint> points;
  const MarkerPoint* find(const std::string& marker) const;
};

/// Reads and validates the JSON (not against a mesh: fit_markers checks indices).
MarkerPoints read_marker_points(const std::filesystem::path& path);
MarkerPoints parse_marker_points(const std::string& text, const std::string& source);
void write_marker_points(const std::filesystem::path& path, const MarkerPoints& points);  ///< atomically

}  // namespace vl::training
