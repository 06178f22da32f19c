// Fitting the model's tongue to measured tongues, phoneme by phoneme (seed sections 4.4-4.5,
// Figures 8-10): the tongue parameters (and the jaw's, when asked) that bring the model's
// tongue surface closest to measured points, in the head's frame.
//
// The error of a measured point is measured along the ray from a fixed origin through it (the
// seed's measure): r = cos(a) (t_model - |q - O|), t_model where the ray from O meets the
// tongue's surface (the crossing nearest q where it meets it more than once) and a the angle
// between the ray and the surface's normal there. The cosine makes it the distance from q to
// the surface's tangent plane at the crossing: along the ray alone, noise of 0.2 mm per axis
// became 1-2 mm where rays graze the long tongue (tongue_fit_test); with it, the noise floor. O defaults to
// 15 mm below the neutral tongue's centroid, under the tongue as an ultrasound probe is, so rays
// cross the dorsum and the mid-sagittal contour near their normals.
// Optionally a share of the tongue's volume change joins the cost: residual
//   volume_weight * (V - V_neutral) / (1 % of V_neutral),
// so with weight 1 a volume change of 1 % costs as much as 1 mm of error at one point.
// Ceres (Levenberg-Marquardt) with exact derivatives: d t_model / d value = sum over the met
// triangle's corners of barycentric weight x (n . d corner / d value) / (n . ray direction)
// (head::TongueModel gives d corner / d value); bounds are the parameters' ranges.
//
//   vl::head::Head head(set);
//   auto result = vl::training::fit_tongue(head, set, observations, {});
//   vl::ParameterSet trained = vl::training::with_fitted_tongue(set, result);
#pragma once
#include <atomic>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include "visemelab/common/phoneme.hpp"
#include "visemelab/head/head.hpp"
#include "visemelab/head/tongue_model.hpp"
#include "visemelab/synthesis/parameter_set.hpp"

namespace vl::training {

/// Measured points of one phoneme's tongue (head frame, mm): a traced mid-sagittal contour
/// (x = 0), or a 3-D surface (often the upper surface only).
struct TongueObservation {
  Phoneme phoneme = Phoneme::SIL;
  std::vector<glm::dvec3> points_mm;
  std::string source;  ///< file (and line) it came from, for messages and the report
};

struct TongueFitOptions {
  /// Parameters to fit; empty: every tongue_* parameter of the set.
  std::vector<std::string> parameters;
  bool fit_jaw = false;        ///< also jaw_rotation
  double volume_weight = 0.0;  ///< >= 0; see above
  int max_iterations = 100;    ///< per solve
  /// The first search (seed section 4.4): the set's target for the phoneme and, for the fitted
  /// parameters, every other phoneme's target are scored by the cost; the phoneme's own target
  /// and the best others, this many in all, each get a short solve (10 iterations), and the two
  /// best of those are solved to convergence; the lowest cost is kept (squared errors, and 5 mm
  /// for each ray that misses the tongue). 0 or 1: one solve from the phoneme's target.
  int first_search_starts = 8;
  /// Cauchy loss with this scale (mm) on every point's residual (0: plain least squares): a point
  /// matched to the wrong part of the surface while the shape is far off weighs less.
  double robust_scale_mm = 0.0;
  std::optional<glm::dvec3> origin_mm;  ///< the rays' origin (default: 15 mm below the neutral tongue's centroid)
  /// Set (from a signal handler) to stop: the phoneme being solved keeps its best step so far and
  /// the rest keep their start; TongueFitResult::interrupted says so.
  const std::atomic<bool>* stop = nullptr;
  /// Throws vl::OptionError naming the field: volume_weight negative or not finite,
  /// max_iterations below 1, first_search_starts negative, a non-finite origin.
  void validate() const;
};

struct PhonemeTongueFit {
  Phoneme phoneme = Phoneme::SIL;
  std::string source;
  std::vector<double> before, after;  ///< fitted parameters' values (order of TongueFitResult::parameters)
  double rms_before_mm = 0.0, rms_after_mm = 0.0;  ///< over the points whose ray meets the model
  std::size_t points = 0, points_unmatched = 0;    ///< unmatched: the ray missed the model (after the fit)
  double volume_before_mm3 = 0.0, volume_after_mm3 = 0.0;
  int iterations = 0;
};

struct TongueFitResult {
  std::vector<std::string> parameters;   ///< names, set order
  std::vector<std::size_t> indices;      ///< their set indices
  glm::dvec3 origin_mm{0.0};
  double neutral_volume_mm3 = 0.0;
  std::vector<PhonemeTongueFit> phonemes;
  bool interrupted = false;
};

/// The parameters a fit varies: `names` (empty: every tongue_* parameter of the set), plus
/// jaw_rotation with `fit_jaw`, in set order. Throws OptionError naming `parameters` (a name the
/// set does not have, or nothing to fit) or `fit_jaw` (no jaw_rotation).
struct FittedParameters {
  std::vector<std::string> names;
  std::vector<std::size_t> indices;
};
FittedParameters fitted_parameters(const ParameterSet& set, const std::vector<std::string>& names, bool fit_jaw);

/// Fits every observation (each phoneme once; the starts come from the first search above). Throws
/// InputError naming the observation's source for a phoneme given twice or with fewer points
/// than parameters, OptionError naming `parameters` for a name the set does not have.
TongueFitResult fit_tongue(const head::Head& head, const ParameterSet& set, const std::vector<TongueObservation>& observations,
                           const TongueFitOptions& options);

/// Each point's error (mm, the fit's measure above) against the model at `values` (set order);
/// 0 for a point whose ray misses the model, counted in `unmatched`. With `facing`, also each
/// point's cosine weight cos(a) (0 where the ray misses).
std::vector<double> tongue_point_errors_mm(const head::TongueModel& model, std::span<const double> values, const glm::dvec3& origin,
                                           std::span<const glm::dvec3> points, std::size_t* unmatched = nullptr,
                                           std::vector<double>* facing = nullptr);

/// `values` (set order) with the fitted parameters `indices` set to `fitted` (their order).
std::vector<double> with_fitted_values(std::vector<double> values, std::span<const std::size_t> indices, std::span<const double> fitted);

/// The rays' default origin: 15 mm below the centroid of the set's neutral tongue.
glm::dvec3 default_tongue_fit_origin_mm(const head::TongueModel& model, const ParameterSet& set);

/// One evaluation of the fit's cost as the solver sees it (its "cycle"): each point's residual
/// (as tongue_point_errors_mm) and its derivatives with respect to the `fitted` set indices,
/// jacobian[k * fitted.size() + m] (mm per unit): cos(a) times the exact derivative of the
/// distance along the ray, the cosine held fixed within a step (iteratively reweighted least
/// squares). For benchmarks and the derivative test.
void tongue_fit_cycle(const head::TongueModel& model, std::span<const double> values, std::span<const std::size_t> fitted,
                      const glm::dvec3& origin, std::span<const glm::dvec3> points, std::vector<double>& residuals,
                      std::vector<double>& jacobian);

/// The input files of a fit, for provenance: each with its SHA-256.
struct TongueFitInputs {
  std::string kind;                       ///< "contours", "surfaces", "epg"
  std::vector<std::string> files;
  std::vector<std::string> sha256;        ///< per file
  nlohmann::ordered_json registration;    ///< DataRegistration::to_json() (tongue_data.hpp)
};

/// `set` with the fitted targets in place of the old ones (everything else unchanged), renamed
/// "<name>-tongue" and described with its provenance: the software version, the date (UTC), the
/// start set's name and SHA-256, and every input file with its SHA-256.
ParameterSet with_fitted_tongue(const ParameterSet& set, const TongueFitResult& result, const TongueFitInputs& inputs);

/// FIT.json (docs/formats.md, "visemelab.tongue-fit.v1"): the inputs and their registration, per
/// phoneme the RMS before and after in mm, iterations, points, volumes and the parameters before
/// and after.
nlohmann::ordered_json tongue_fit_json(const TongueFitResult& result, const TongueFitInputs& inputs);
/// The part of FIT.json every kind of tongue fit shares: format, software version, date, inputs.
nlohmann::ordered_json tongue_fit_header_json(const TongueFitInputs& inputs);

}  // namespace vl::training
