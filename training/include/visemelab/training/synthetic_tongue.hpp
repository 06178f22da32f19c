// Measured tongues with a known answer (tongue-fit tests and benchmark): points of the model's
// own tongue (before collision) at a hidden parameter vector, as a lab's instruments would give
// them: the whole surface, the upper surface only (ultrasound sees the surface facing the probe:
// vertices whose normal points up), or the mid-sagittal contour of the dorsum (a traced MRI or
// X-ray: the upper surface's crossings with x = 0). A share of the points is dropped and each
// coordinate gets Gaussian noise (in the plane only, for a contour).
//
//   std::mt19937_64 rng(41);
//   auto truth = vl::training::hidden_tongue_values(set, t, 0.25, rng);
//   auto pts = vl::training::synthetic_tongue_points(model, truth, vl::training::TongueDataKind::Contour, {}, rng);
#pragma once
#include <cstdint>
#include <random>
#include <vector>

#include <glm/vec3.hpp>

#include "visemelab/head/tongue_model.hpp"
#include "visemelab/synthesis/parameter_set.hpp"

namespace vl::training {

enum class TongueDataKind { Surface, UpperSurface, Contour };

struct SyntheticTongueOptions {
  double noise_mm = 0.2;        ///< standard deviation per coordinate
  double missing_fraction = 0.3;
};

/// One exact sample of the data's kind on the model's surface: vertex a (b == a, t == 0), or for
/// a contour the point t of the way from vertex a to vertex b where their edge crosses x = 0;
/// with the surface's unit normal there (for a contour, its direction in the plane).
struct TongueSample {
  std::uint32_t a = 0, b = 0;
  double t = 0.0;
  glm::dvec3 point_mm{0.0}, normal{0.0};
};
/// Every sample the kind of data can see, without noise or loss: the points below come from these.
std::vector<TongueSample> tongue_surface_samples(const head::TongueModel& model, const std::vector<double>& values, TongueDataKind kind);

/// The samples above, a share dropped and noise added.
std::vector<glm::dvec3> synthetic_tongue_points(const head::TongueModel& model, const std::vector<double>& values, TongueDataKind kind,
                                                const SyntheticTongueOptions& options, std::mt19937_64& rng);

/// The set's target values for `phoneme` with every tongue_* parameter moved by up to
/// `fraction` of its range either way (kept inside the range).
std::vector<double> hidden_tongue_values(const ParameterSet& set, Phoneme phoneme, double fraction, std::mt19937_64& rng);

}  // namespace vl::training
