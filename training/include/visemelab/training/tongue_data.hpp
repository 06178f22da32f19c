// Measured tongues for `fit-tongue`, read from the files a lab has (docs/formats.md §9, "Tongue
// data"), and brought into the head's frame:
//  - traced mid-sagittal contours (MRI, X-ray): CSV `phoneme,point,x_mm,y_mm` in the head's
//    mid-sagittal plane (x_mm forward = the head's +z, y_mm up = +y, x = 0), or
//    `phoneme,point,x_px,y_px` in image pixels (rows down) with landmarks;
//  - 3-D point clouds (ultrasound: the upper surface, often partial): DIR/<phoneme>.ply or .obj,
//    vertices only or a mesh, read with OpenMesh; head mm, or with landmarks;
//  - landmarks: CSV `name,x,y` (contours) or `name,x,y,z` (clouds) giving named anatomical
//    points of the head (anatomical_landmarks) in the data's coordinates. A similarity transform
//    from the data's coordinates to the head's is fitted to them (Umeyama 1991; at least two for
//    contours, three for clouds) and reported.
//
// Misregistered data are caught, not fitted: a transform whose landmark residual, rotation or
// scale is implausible, or data that after registration do not lie where a tongue can be (their
// spread or their distance from the neutral tongue), is an InputError naming the file and the
// figure; milder doubts become warnings carried into the fit report (DataRegistration::warnings).
//
//   vl::head::Head head(set);
//   vl::training::TongueData d = vl::training::read_contours("mri.csv", head, "landmarks.csv");
//   auto result = vl::training::fit_tongue(head, set, d.observations, {});
#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include "visemelab/head/head.hpp"
#include "visemelab/training/tongue_fit.hpp"

namespace vl::training {

/// A named anatomical point of the head (fixed with the skull), in head mm.
struct NamedLandmark {
  std::string name;
  glm::dvec3 head_mm{0.0};
  bool midline = false;   ///< on the mid-sagittal plane (usable for contours)
  std::string what;       ///< one line for --help and the docs
};
/// upper_incisor_edge, palate_front, palate_vault, palate_junction (midline); upper_molar_left,
/// upper_molar_right.
std::vector<NamedLandmark> anatomical_landmarks(const head::Head& head);

/// How the data were brought into the head's frame: head = scale * rotation * data + translation
/// (for contours, data = (0, y, x) of the file's (x, y), image rows turned up for pixels).
struct DataRegistration {
  bool from_landmarks = false;
  std::string landmarks_file, landmarks_sha256;
  std::vector<std::string> landmarks;   ///< names used
  double scale = 1.0;                   ///< head mm per data unit
  double rotation_deg = 0.0;            ///< angle of the rotation
  glm::dmat3 rotation{1.0};
  glm::dvec3 translation_mm{0.0};
  double landmark_rms_mm = 0.0;         ///< residual of the landmarks after the transform
  std::vector<std::string> warnings;
  glm::dvec3 apply(const glm::dvec3& data) const { return scale * (rotation * data) + translation_mm; }
  nlohmann::ordered_json to_json() const;
};

struct TongueData {
  std::vector<TongueObservation> observations;  ///< head mm, in the order the phonemes first appear
  DataRegistration registration;
  std::vector<std::filesystem::path> files;     ///< every file read (for provenance)
};

/// Reads a contours CSV (mm or pixel columns; pixels need `landmarks`). Throws InputError naming
/// the file and line: an unknown phoneme, a point number repeated within a phoneme, a missing or
/// non-numeric coordinate, pixel columns without landmarks; and the misregistration checks above.
TongueData read_contours(const std::filesystem::path& csv, const head::Head& head,
                         const std::optional<std::filesystem::path>& landmarks);

/// Reads DIR/<phoneme>.ply|.obj (ARPAbet, any case), one cloud per phoneme. Throws InputError
/// naming the file: an unreadable file, a name that is not a phoneme, a phoneme given twice, an
/// empty cloud, a folder with no cloud; and the misregistration checks above.
TongueData read_surfaces(const std::filesystem::path& dir, const head::Head& head,
                         const std::optional<std::filesystem::path>& landmarks);

}  // namespace vl::training
