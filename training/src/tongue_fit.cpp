// vl::training::fit_tongue (tongue_fit.hpp).
#include "visemelab/training/tongue_fit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>
#include <string>

#include <ceres/ceres.h>
#include <glm/geometric.hpp>

#include "bounded_solve.hpp"
#include "first_search.hpp"
#include "tongue_rays.hpp"
#include "visemelab/common/clock.hpp"
#include "visemelab/common/error.hpp"
#include "visemelab/common/version.hpp"
#include "visemelab/head/tongue_model.hpp"

namespace vl::training {
namespace {

/// The default origin lies this far below the neutral tongue's centroid (under the tongue, as an
/// ultrasound probe sees it): rays from there cross the dorsum, the blade and the contour near
/// their normals. From the centroid itself they graze the long tongue's upper surface, and noise
/// of 0.2 mm per axis gave 1.0-2.1 mm RMS along the rays at the true shape; from 15 mm below,
/// 0.31-0.37 mm (tongue_fit_test).
constexpr double kOriginBelowCentroid_mm = 15.0;

/// What a ray that misses the tongue costs in the first search and in the choice among solves (a
/// shape that ends before the data is not a good one); the solver itself gives a miss no residual.
constexpr double kMissedRay_mm = 5.0;

/// |cos| of the angle between the ray and the met triangle's normal (false: degenerate).
bool crossing_facing(std::span<const glm::dvec3> p, std::span<const std::uint32_t> tri, const RayMatch& m, double& facing) {
  const glm::dvec3 normal = glm::cross(p[tri[3 * m.triangle + 1]] - p[tri[3 * m.triangle]], p[tri[3 * m.triangle + 2]] - p[tri[3 * m.triangle]]);
  const double n_len = glm::length(normal);
  if (n_len == 0.0) return false;
  facing = std::abs(glm::dot(normal, m.direction)) / n_len;
  return facing > 0.0;
}

/// All residuals of one phoneme: one per measured point, then the volume's (if weighted).
class TongueCost : public ceres::CostFunction {
 public:
  TongueCost(const head::TongueModel& model, std::vector<double> start, std::vector<std::size_t> fitted, TongueRays& rays,
             double volume_weight, double neutral_volume)
      : model_(model), values_(std::move(start)), fitted_(std::move(fitted)), rays_(rays), volume_weight_(volume_weight),
        neutral_volume_(neutral_volume) {
    set_num_residuals(static_cast<int>(rays.measured_mm().size()) + (volume_weight > 0.0 ? 1 : 0));
    mutable_parameter_block_sizes()->push_back(static_cast<int>(fitted_.size()));
  }

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    std::vector<double> v = values_;
    for (std::size_t m = 0; m < fitted_.size(); ++m) v[fitted_[m]] = parameters[0][m];
    const bool want_jac = jacobians != nullptr && jacobians[0] != nullptr;
    if (want_jac) model_.evaluate(v, fitted_, positions_, jacobian_);
    else model_.evaluate(v, positions_);
    rays_.match(positions_, model_.triangles(), matches_);
    const std::size_t m_count = fitted_.size(), n = matches_.size();
    const std::vector<std::uint32_t>& tri = model_.triangles();
    for (std::size_t k = 0; k < n; ++k) {
      const RayMatch& m = matches_[k];
      residuals[k] = 0.0;
      double* row = want_jac ? jacobians[0] + k * m_count : nullptr;
      if (row)
        for (std::size_t c = 0; c < m_count; ++c) row[c] = 0.0;
      // A ray that misses costs nothing here: noisy points near the silhouette (as seen from the
      // origin) miss or meet by chance, and a constant miss made the solver bend whole surfaces
      // to catch them. The choice among solves counts misses instead (search_cost).
      if (!m.hit) continue;
      const std::uint32_t a = tri[3 * m.triangle], b = tri[3 * m.triangle + 1], cc = tri[3 * m.triangle + 2];
      const glm::dvec3 normal = glm::cross(positions_[b] - positions_[a], positions_[cc] - positions_[a]);
      const double n_len = glm::length(normal), along = glm::dot(normal, m.direction);
      if (along == 0.0 || n_len == 0.0) continue;
      const double facing = std::abs(along) / n_len;
      residuals[k] = facing * (m.model_mm - rays_.measured_mm()[k]);
      if (!row) continue;
      // The crossing moves with the triangle's plane: d t = n . (sum_j b_j d corner_j) / (n . dir).
      // The cosine is a weight, re-evaluated at every step and held fixed within it (iteratively
      // reweighted least squares): with its own derivative in the Jacobian the solver stopped
      // short of the noise floor more often (the met triangle changes between steps).
      for (std::size_t c = 0; c < m_count; ++c) {
        const glm::dvec3 d = m.b0 * jacobian_[a * m_count + c] + m.b1 * jacobian_[b * m_count + c] + m.b2 * jacobian_[cc * m_count + c];
        row[c] = facing * glm::dot(normal, d) / along;
      }
    }
    if (volume_weight_ > 0.0) {
      std::vector<glm::dvec3> grad;
      const double vol = head::closed_volume_mm3(positions_, tri, want_jac ? &grad : nullptr);
      const double scale = volume_weight_ / (0.01 * neutral_volume_);
      residuals[n] = scale * (vol - neutral_volume_);
      if (want_jac) {
        double* row = jacobians[0] + n * m_count;
        for (std::size_t c = 0; c < m_count; ++c) {
          double s = 0.0;
          for (std::size_t i = 0; i < positions_.size(); ++i) s += glm::dot(grad[i], jacobian_[i * m_count + c]);
          row[c] = scale * s;
        }
      }
    }
    return true;
  }

  const std::vector<RayMatch>& last_matches() const { return matches_; }

 private:
  const head::TongueModel& model_;
  std::vector<double> values_;
  std::vector<std::size_t> fitted_;
  TongueRays& rays_;
  double volume_weight_, neutral_volume_;
  mutable std::vector<glm::dvec3> positions_, jacobian_;
  mutable std::vector<RayMatch> matches_;
};

struct Errors {
  double rms_mm = 0.0;
  std::size_t unmatched = 0;
  double volume_mm3 = 0.0;
};
Errors errors_at(const head::TongueModel& model, std::span<const double> values, const glm::dvec3& origin,
                 std::span<const glm::dvec3> points) {
  Errors e;
  const std::vector<double> r = tongue_point_errors_mm(model, values, origin, points, &e.unmatched);
  double sum = 0.0;
  for (double x : r) sum += x * x;
  const std::size_t used = r.size() - e.unmatched;
  e.rms_mm = used > 0 ? std::sqrt(sum / static_cast<double>(used)) : 0.0;
  std::vector<glm::dvec3> p;
  model.evaluate(values, p);
  e.volume_mm3 = head::closed_volume_mm3(p, model.triangles());
  return e;
}

/// The first search: each start's short solve, and how many of them go on to convergence.
constexpr int kShortSolveIterations = 10;
constexpr std::size_t kFinalists = 2;

/// The first search's score, and the choice among solves: the squared errors plus, for each ray
/// that misses the shape, a miss of kMissedRay_mm.
double search_cost(const head::TongueModel& model, std::span<const double> values, const glm::dvec3& origin,
                   std::span<const glm::dvec3> points) {
  std::size_t missed = 0;
  double sum = 0.0;
  for (double r : tongue_point_errors_mm(model, values, origin, points, &missed)) sum += r * r;
  return sum + static_cast<double>(missed) * kMissedRay_mm * kMissedRay_mm;
}

}  // namespace

std::vector<double> tongue_point_errors_mm(const head::TongueModel& model, std::span<const double> values, const glm::dvec3& origin,
                                           std::span<const glm::dvec3> points, std::size_t* unmatched, std::vector<double>* facing_out) {
  TongueRays rays(origin, points);
  std::vector<glm::dvec3> p;
  model.evaluate(values, p);
  std::vector<RayMatch> matches;
  rays.match(p, model.triangles(), matches);
  std::vector<double> r(matches.size(), 0.0);
  if (facing_out) facing_out->assign(matches.size(), 0.0);
  std::size_t missed = 0;
  for (std::size_t k = 0; k < matches.size(); ++k) {
    double facing = 0.0;
    if (matches[k].hit && crossing_facing(p, model.triangles(), matches[k], facing)) {
      r[k] = facing * (matches[k].model_mm - rays.measured_mm()[k]);
      if (facing_out) (*facing_out)[k] = facing;
    } else {
      ++missed;
    }
  }
  if (unmatched) *unmatched = missed;
  return r;
}

FittedParameters fitted_parameters(const ParameterSet& set, const std::vector<std::string>& names, bool fit_jaw) {
  FittedParameters f;
  const std::vector<ParameterSpec>& specs = set.parameters();
  if (names.empty()) {
    for (std::size_t k = 0; k < specs.size(); ++k)
      if (specs[k].name.rfind("tongue_", 0) == 0) f.indices.push_back(k);
  } else {
    for (const std::string& name : names) {
      const auto k = set.index_of(name);
      if (!k) throw OptionError("parameters", "'" + name + "' is not a parameter of set '" + set.name() + "'");
      f.indices.push_back(*k);
    }
  }
  if (fit_jaw) {
    const auto k = set.index_of("jaw_rotation");
    if (!k) throw OptionError("fit_jaw", "set '" + set.name() + "' has no jaw_rotation");
    if (std::find(f.indices.begin(), f.indices.end(), *k) == f.indices.end()) f.indices.push_back(*k);
  }
  std::sort(f.indices.begin(), f.indices.end());
  f.indices.erase(std::unique(f.indices.begin(), f.indices.end()), f.indices.end());
  if (f.indices.empty()) throw OptionError("parameters", "set '" + set.name() + "' has no tongue parameters to fit");
  for (std::size_t k : f.indices) f.names.push_back(specs[k].name);
  return f;
}

nlohmann::ordered_json tongue_fit_header_json(const TongueFitInputs& inputs) {
  nlohmann::ordered_json doc;
  doc["format"] = "visemelab.tongue-fit.v1";
  doc["software_version"] = software_version();
  doc["date"] = utc_now_iso8601();
  nlohmann::ordered_json files = nlohmann::ordered_json::array();
  for (std::size_t k = 0; k < inputs.files.size(); ++k) files.push_back({{"path", inputs.files[k]}, {"sha256", inputs.sha256[k]}});
  doc["inputs"] = {{"kind", inputs.kind}, {"files", files}, {"registration", inputs.registration}};
  return doc;
}

std::vector<double> with_fitted_values(std::vector<double> values, std::span<const std::size_t> indices, std::span<const double> fitted) {
  for (std::size_t m = 0; m < indices.size(); ++m) values[indices[m]] = fitted[m];
  return values;
}

glm::dvec3 default_tongue_fit_origin_mm(const head::TongueModel& model, const ParameterSet& set) {
  std::vector<double> values;
  for (const ParameterSpec& p : set.parameters()) values.push_back(p.neutral);
  std::vector<glm::dvec3> neutral;
  model.evaluate(values, neutral);
  glm::dvec3 c(0.0);
  for (const glm::dvec3& p : neutral) c += p;
  return c / static_cast<double>(neutral.size()) - glm::dvec3(0.0, kOriginBelowCentroid_mm, 0.0);
}

void tongue_fit_cycle(const head::TongueModel& model, std::span<const double> values, std::span<const std::size_t> fitted,
                      const glm::dvec3& origin, std::span<const glm::dvec3> points, std::vector<double>& residuals,
                      std::vector<double>& jacobian) {
  TongueRays rays(origin, points);
  std::vector<double> start(values.begin(), values.end());
  std::vector<double> x;
  for (std::size_t k : fitted) x.push_back(values[k]);
  const TongueCost cost(model, start, std::vector<std::size_t>(fitted.begin(), fitted.end()), rays, 0.0, 1.0);
  residuals.assign(points.size(), 0.0);
  jacobian.assign(points.size() * fitted.size(), 0.0);
  const double* params[] = {x.data()};
  double* jac[] = {jacobian.data()};
  cost.Evaluate(params, residuals.data(), jac);
}

void TongueFitOptions::validate() const {
  if (!std::isfinite(volume_weight) || volume_weight < 0.0)
    throw OptionError("volume_weight", "must be a number >= 0, got " + std::to_string(volume_weight));
  if (max_iterations < 1) throw OptionError("max_iterations", "must be at least 1, got " + std::to_string(max_iterations));
  if (first_search_starts < 0)
    throw OptionError("first_search_starts", "must be >= 0 (0: no search), got " + std::to_string(first_search_starts));
  if (origin_mm && !(std::isfinite(origin_mm->x) && std::isfinite(origin_mm->y) && std::isfinite(origin_mm->z)))
    throw OptionError("origin_mm", "must be finite");
}

TongueFitResult fit_tongue(const head::Head& head, const ParameterSet& set, const std::vector<TongueObservation>& observations,
                           const TongueFitOptions& options) {
  options.validate();
  TongueFitResult result;
  const std::vector<ParameterSpec>& specs = set.parameters();
  const FittedParameters fp = fitted_parameters(set, options.parameters, options.fit_jaw);
  result.parameters = fp.names;
  result.indices = fp.indices;

  // Check every observation before solving anything.
  std::set<Phoneme> seen;
  for (const TongueObservation& o : observations) {
    if (!seen.insert(o.phoneme).second) throw InputError(o.source, "phoneme /" + std::string(arpabet(o.phoneme)) + "/ is given twice");
    if (o.points_mm.size() < result.indices.size())
      throw InputError(o.source, "/" + std::string(arpabet(o.phoneme)) + "/ has " + std::to_string(o.points_mm.size()) +
                                     " points, fewer than the " + std::to_string(result.indices.size()) + " parameters fitted");
  }

  const head::TongueModel model(head);
  std::vector<double> neutral_values;
  for (const ParameterSpec& p : specs) neutral_values.push_back(p.neutral);
  std::vector<glm::dvec3> neutral;
  model.evaluate(neutral_values, neutral);
  result.neutral_volume_mm3 = head::closed_volume_mm3(neutral, model.triangles());
  result.origin_mm = options.origin_mm ? *options.origin_mm : default_tongue_fit_origin_mm(model, set);

  for (const TongueObservation& o : observations) {
    if (options.stop && options.stop->load()) {
      result.interrupted = true;
      break;
    }
    const std::vector<double> start = set.targets(o.phoneme);
    PhonemeTongueFit fit;
    fit.phoneme = o.phoneme;
    fit.source = o.source;
    fit.points = o.points_mm.size();
    TongueRays rays(result.origin_mm, o.points_mm);
    const Errors before = errors_at(model, start, result.origin_mm, o.points_mm);
    fit.rms_before_mm = before.rms_mm;
    fit.volume_before_mm3 = before.volume_mm3;
    for (std::size_t k : result.indices) fit.before.push_back(start[k]);
    // The first search's starts each get a short solve; the best kFinalists of those go on to
    // convergence, and the lowest cost is kept.
    const auto cost = [&](const std::vector<double>& v) { return search_cost(model, v, result.origin_mm, o.points_mm); };
    struct Run {
      std::vector<double> start, x;
      double cost = 0.0;
    };
    std::vector<Run> runs;
    fit.iterations = 0;
    const auto solve = [&](Run& run, int iterations) {
      const BoundedSolve solved =
          solve_bounded(new TongueCost(model, run.start, result.indices, rays, options.volume_weight, result.neutral_volume_mm3),
                        options.robust_scale_mm > 0.0 ? new ceres::CauchyLoss(options.robust_scale_mm) : nullptr, run.x, set,
                        result.indices, iterations, options.stop, 1e-10);
      fit.iterations += solved.iterations;
      run.cost = cost(with_fitted_values(run.start, result.indices, run.x));
      if (solved.stopped) result.interrupted = true;
    };
    const std::vector<SearchStart> starts = first_search_starts(set, o.phoneme, result.indices, options.first_search_starts, cost);
    for (const SearchStart& s : starts) {
      if (result.interrupted) break;
      Run run{s.values, {}, 0.0};
      for (std::size_t k : result.indices) run.x.push_back(s.values[k]);
      if (starts.size() > 1) solve(run, std::min(kShortSolveIterations, options.max_iterations));
      runs.push_back(std::move(run));
    }
    std::stable_sort(runs.begin(), runs.end(), [](const Run& a, const Run& b) { return a.cost < b.cost; });
    if (runs.size() > kFinalists) runs.resize(kFinalists);
    for (Run& run : runs)
      if (!result.interrupted) solve(run, options.max_iterations);
    std::stable_sort(runs.begin(), runs.end(), [](const Run& a, const Run& b) { return a.cost < b.cost; });
    const std::vector<double> end = runs.empty() ? start : with_fitted_values(start, result.indices, runs.front().x);
    for (std::size_t k : result.indices) fit.after.push_back(end[k]);
    const Errors after = errors_at(model, end, result.origin_mm, o.points_mm);
    fit.rms_after_mm = after.rms_mm;
    fit.points_unmatched = after.unmatched;
    fit.volume_after_mm3 = after.volume_mm3;
    result.phonemes.push_back(std::move(fit));
  }
  return result;
}

ParameterSet with_fitted_tongue(const ParameterSet& set, const TongueFitResult& result, const TongueFitInputs& inputs) {
  ParameterSet out = set;
  out.set_name(set.name() + "-tongue");
  std::ostringstream d;
  d << "Tongue targets fitted by visemelab " << software_version() << " (visemelab fit-tongue) on " << utc_now_iso8601()
    << " from set '" << set.name() << "' (sha256 " << set.sha256() << ") to " << inputs.kind;
  for (std::size_t k = 0; k < inputs.files.size(); ++k) d << (k ? ", " : " ") << inputs.files[k] << " (sha256 " << inputs.sha256[k] << ")";
  d << "; phonemes";
  for (const PhonemeTongueFit& f : result.phonemes) d << " " << arpabet(f.phoneme);
  d << "; parameters";
  for (const std::string& p : result.parameters) d << " " << p;
  if (result.interrupted) d << "; INTERRUPTED (best so far)";
  d << ".";
  out.set_description(d.str());
  for (const PhonemeTongueFit& f : result.phonemes)
    for (std::size_t m = 0; m < result.indices.size(); ++m) {
      Definition d = set.definition(f.phoneme, result.indices[m]);
      d.target = f.after[m];
      out.set_definition(f.phoneme, result.indices[m], d);
    }
  return out;
}

nlohmann::ordered_json tongue_fit_json(const TongueFitResult& r, const TongueFitInputs& inputs) {
  nlohmann::ordered_json doc = tongue_fit_header_json(inputs);
  doc["data"] = inputs.kind;
  doc["origin_mm"] = {r.origin_mm.x, r.origin_mm.y, r.origin_mm.z};
  doc["neutral_volume_mm3"] = r.neutral_volume_mm3;
  doc["parameters"] = r.parameters;
  doc["interrupted"] = r.interrupted;
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const PhonemeTongueFit& f : r.phonemes) {
    nlohmann::ordered_json e;
    e["phoneme"] = std::string(arpabet(f.phoneme));
    e["source"] = f.source;
    e["points"] = f.points;
    e["points_unmatched"] = f.points_unmatched;
    e["rms_before_mm"] = f.rms_before_mm;
    e["rms_after_mm"] = f.rms_after_mm;
    e["iterations"] = f.iterations;
    e["volume_before_mm3"] = f.volume_before_mm3;
    e["volume_after_mm3"] = f.volume_after_mm3;
    nlohmann::ordered_json params;
    for (std::size_t m = 0; m < r.parameters.size(); ++m) params[r.parameters[m]] = {{"before", f.before[m]}, {"after", f.after[m]}};
    e["parameters"] = params;
    list.push_back(e);
  }
  doc["phonemes"] = list;
  return doc;
}

}  // namespace vl::training
