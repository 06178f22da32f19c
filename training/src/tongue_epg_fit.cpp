// Tongue fit to EPG (tongue_epg_fit.hpp).
#include "visemelab/training/tongue_epg_fit.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include <ceres/ceres.h>
#include <glm/geometric.hpp>

#include "bounded_solve.hpp"
#include "first_search.hpp"
#include "visemelab/common/error.hpp"
#include "visemelab/head/triangle_set.hpp"

namespace vl::training {
namespace {

constexpr double kNoTongue_mm = 10.0;       // s_e where no tongue lies along the electrode's line
constexpr double kRayStart_mm = 25.0;       // the line is searched this far on either side
constexpr double kLineRadius_mm = 6.0;      // triangles farther from the line are skipped at once

double softplus(double x) { return x > 30.0 ? x : std::log1p(std::exp(x)); }

/// s_e for every electrode (see the header): the signed distance along the electrode's normal
/// from it to the tongue surface `p`.
std::vector<double> signed_distances(const std::vector<epg::PlacedElectrode>& electrodes, const std::vector<glm::dvec3>& p,
                                     const std::vector<std::uint32_t>& tri) {
  std::vector<double> out;
  out.reserve(electrodes.size());
  for (const epg::PlacedElectrode& e : electrodes) {
    const glm::dvec3 at(e.position_mm), n = glm::normalize(glm::dvec3(e.normal));
    const glm::dvec3 start = at - kRayStart_mm * n;  // above the palate, looking down along n
    double best = -1.0;
    bool entering = false;
    for (std::size_t t = 0; t < tri.size(); t += 3) {
      const glm::dvec3 &a = p[tri[t]], &b = p[tri[t + 1]], &c = p[tri[t + 2]];
      const glm::dvec3 centre = (a + b + c) / 3.0, off = centre - at;
      if (glm::length(off - glm::dot(off, n) * n) > kLineRadius_mm) continue;
      const double d = head::ray_triangle_distance(start, n, a, b, c);
      if (d < 0.0 || d > 2.0 * kRayStart_mm || (best >= 0.0 && d >= best)) continue;
      best = d;
      entering = glm::dot(glm::cross(b - a, c - a), n) < 0.0;  // outward normal against the ray: into the tongue
    }
    // The first surface met coming down: entering the tongue there puts it at s = d - start; if
    // the first face met is one the ray leaves by, the line started inside the tongue, which
    // reaches above the search start: deep past the palate.
    if (best < 0.0) out.push_back(kNoTongue_mm);
    else out.push_back(entering ? best - kRayStart_mm : -kRayStart_mm);
  }
  return out;
}

class EpgCost : public ceres::CostFunction {
 public:
  EpgCost(const epg::SyntheticEpg& epg, const head::TongueModel& model, const ParameterSet& set, std::vector<double> start,
          std::vector<std::size_t> fitted, const std::vector<bool>& target, const EpgFitOptions& o)
      : epg_(epg), model_(model), values_(std::move(start)), fitted_(std::move(fitted)), target_(target), o_(o) {
    for (std::size_t k : fitted_) step_.push_back(1e-3 * set.parameters()[k].range());
    set_num_residuals(static_cast<int>(target.size()));
    mutable_parameter_block_sizes()->push_back(static_cast<int>(fitted_.size()));
  }

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    std::vector<double> v = values_;
    for (std::size_t m = 0; m < fitted_.size(); ++m) v[fitted_[m]] = parameters[0][m];
    const std::vector<double> r = residuals_at(v);
    std::copy(r.begin(), r.end(), residuals);
    if (jacobians == nullptr || jacobians[0] == nullptr) return true;
    const std::size_t n = r.size(), m_count = fitted_.size();
    for (std::size_t m = 0; m < m_count; ++m) {
      std::vector<double> a = v, b = v;
      a[fitted_[m]] += step_[m];
      b[fitted_[m]] -= step_[m];
      const std::vector<double> ra = residuals_at(a), rb = residuals_at(b);
      for (std::size_t k = 0; k < n; ++k) jacobians[0][k * m_count + m] = (ra[k] - rb[k]) / (2.0 * step_[m]);
    }
    return true;
  }

 private:
  std::vector<double> residuals_at(const std::vector<double>& v) const {
    model_.evaluate(v, positions_);
    const std::vector<double> s = signed_distances(epg_.electrodes(), positions_, model_.triangles());
    const double w = o_.softness_mm, dc = epg_.options().contact_distance_mm;
    std::vector<double> r(s.size());
    for (std::size_t k = 0; k < s.size(); ++k)
      r[k] = target_[k] ? w * softplus((s[k] - dc) / w) : w * softplus((dc + o_.open_margin_mm - s[k]) / w);
    return r;
  }

  const epg::SyntheticEpg& epg_;
  const head::TongueModel& model_;
  std::vector<double> values_;
  std::vector<std::size_t> fitted_;
  std::vector<double> step_;
  const std::vector<bool>& target_;
  const EpgFitOptions& o_;
  mutable std::vector<glm::dvec3> positions_;
};

std::vector<bool> synthetic_contacts(const epg::SyntheticEpg& epg, const std::vector<double>& values, head::HeadMesh& mesh) {
  epg.head().deform(values, mesh);  // with the collision pass
  return epg.contacts(mesh);
}

}  // namespace

void EpgFitOptions::validate() const {
  if (!(softness_mm > 0.0) || !std::isfinite(softness_mm)) throw OptionError("softness_mm", "must be > 0, got " + std::to_string(softness_mm));
  if (!(open_margin_mm >= 0.0) || !std::isfinite(open_margin_mm))
    throw OptionError("open_margin_mm", "must be >= 0, got " + std::to_string(open_margin_mm));
  if (max_iterations < 1) throw OptionError("max_iterations", "must be at least 1, got " + std::to_string(max_iterations));
  if (first_search_starts < 0)
    throw OptionError("first_search_starts", "must be >= 0 (0: no search), got " + std::to_string(first_search_starts));
}

std::vector<EpgTarget> epg_targets(const epg::EpgRecording& recording, const Segments& segments, const std::string& source) {
  std::vector<EpgTarget> out;
  std::map<Phoneme, std::size_t> slot;
  std::map<Phoneme, std::vector<std::size_t>> counts;
  for (const Segment& s : segments) {
    if (s.phoneme == Phoneme::SIL) continue;
    const double third = s.duration_s() / 3.0, lo = s.start_s + third, hi = s.end_s - third;
    std::size_t frames = 0;
    auto [it, fresh] = slot.try_emplace(s.phoneme, out.size());
    if (fresh) {
      out.push_back({s.phoneme, {}, 0, source + " /" + std::string(arpabet(s.phoneme)) + "/"});
      counts[s.phoneme].assign(recording.electrodes.size(), 0);
    }
    std::vector<std::size_t>& c = counts[s.phoneme];
    for (const epg::EpgFrame& f : recording.frames) {
      if (f.time_s < lo || f.time_s > hi) continue;
      ++frames;
      for (std::size_t e = 0; e < c.size(); ++e) c[e] += f.contact[e] ? 1 : 0;
    }
    if (frames == 0)
      throw InputError(source, "no EPG frame falls in the middle third of the /" + std::string(arpabet(s.phoneme)) + "/ segment " +
                                   std::to_string(s.start_s) + "-" + std::to_string(s.end_s) + " s (do the segments belong to this recording?)");
    out[it->second].frames += frames;
  }
  if (out.empty()) throw InputError(source, "the segments hold no phoneme but silence");
  for (EpgTarget& t : out) {
    const std::vector<std::size_t>& c = counts[t.phoneme];
    for (std::size_t e = 0; e < c.size(); ++e) t.contact.push_back(2 * c[e] >= t.frames);
  }
  return out;
}

double dice_coefficient(const std::vector<bool>& a, const std::vector<bool>& b) {
  std::size_t both = 0, na = 0, nb = 0;
  for (std::size_t k = 0; k < std::min(a.size(), b.size()); ++k) {
    both += a[k] && b[k];
    na += a[k];
    nb += b[k];
  }
  return na + nb == 0 ? 1.0 : 2.0 * static_cast<double>(both) / static_cast<double>(na + nb);
}

std::vector<double> epg_signed_distances_mm(const epg::SyntheticEpg& epg, const head::TongueModel& model, std::span<const double> values) {
  std::vector<glm::dvec3> p;
  model.evaluate(values, p);
  return signed_distances(epg.electrodes(), p, model.triangles());
}

EpgFitResult fit_tongue_to_epg(const epg::SyntheticEpg& epg, const ParameterSet& set, const std::vector<EpgTarget>& targets,
                               const EpgFitOptions& options) {
  options.validate();
  EpgFitResult result;
  result.electrodes = epg.ids();
  const FittedParameters fp = fitted_parameters(set, options.parameters, options.fit_jaw);
  result.parameters = fp.names;
  result.indices = fp.indices;
  for (const EpgTarget& t : targets)
    if (t.contact.size() != result.electrodes.size())
      throw InputError(t.source, "has " + std::to_string(t.contact.size()) + " electrodes; the layout on the palate has " +
                                     std::to_string(result.electrodes.size()));
  const head::TongueModel model(epg.head());
  head::HeadMesh mesh = epg.head().neutral();
  for (const EpgTarget& t : targets) {
    if (options.stop && options.stop->load()) {
      result.interrupted = true;
      break;
    }
    const std::vector<double> start = set.targets(t.phoneme);
    PhonemeEpgFit fit;
    fit.phoneme = t.phoneme;
    fit.source = t.source;
    fit.target = t.contact;
    std::vector<double> x;
    for (std::size_t k : result.indices) x.push_back(start[k]);
    fit.before = x;
    fit.contacts_before = synthetic_contacts(epg, start, mesh);
    fit.dice_before = dice_coefficient(fit.contacts_before, t.contact);
    // From each of the first search's starts (scored by the surrogate), two solves, and the one
    // whose synthetic EPG (with the collision pass) matches the data best is kept: the surrogate
    // at its softness alone, and coarse to fine (4x, 2x, then 1x the softness, each starting
    // where the last ended; a soft surrogate sees contacts millimetres away and moves the tongue
    // as a whole). Neither wins everywhere: on perturbed baseline targets the direct solve
    // reached Dice 0.95 for /k/ where coarse to fine stopped at 0.75, and coarse to fine 0.96 for
    // /t/ where the direct one stopped at 0.89.
    const auto surrogate = [&](const std::vector<double>& v) {
      EpgCost c(epg, model, set, v, result.indices, t.contact, options);
      std::vector<double> xv, r(t.contact.size());
      for (std::size_t k : result.indices) xv.push_back(v[k]);
      const double* params[] = {xv.data()};
      c.Evaluate(params, r.data(), nullptr);
      double sum = 0.0;
      for (double q : r) sum += q * q;
      return sum;
    };
    double best_dice = -1.0;
    std::vector<double> best_x = x;
    fit.iterations = 0;
    for (const SearchStart& from : first_search_starts(set, t.phoneme, result.indices, options.first_search_starts, surrogate)) {
      std::vector<double> x0;
      for (std::size_t k : result.indices) x0.push_back(from.values[k]);
      for (const std::vector<double>& scales : {std::vector<double>{1.0}, std::vector<double>{4.0, 2.0, 1.0}}) {
        x = x0;
        for (const double scale : scales) {
          EpgFitOptions stage = options;
          stage.softness_mm = options.softness_mm * scale;
          const BoundedSolve solved = solve_bounded(new EpgCost(epg, model, set, from.values, result.indices, t.contact, stage), nullptr,
                                                    x, set, result.indices, options.max_iterations, options.stop);
          fit.iterations += solved.iterations;
          if (solved.stopped) result.interrupted = true;
          if (result.interrupted) break;
        }
        const double d = dice_coefficient(synthetic_contacts(epg, with_fitted_values(from.values, result.indices, x), mesh), t.contact);
        if (d > best_dice) best_dice = d, best_x = x;
        if (result.interrupted) break;
      }
      if (result.interrupted) break;
    }
    x = best_x;
    fit.after = x;
    fit.contacts_after = synthetic_contacts(epg, with_fitted_values(start, result.indices, x), mesh);
    fit.dice_after = dice_coefficient(fit.contacts_after, t.contact);
    result.phonemes.push_back(std::move(fit));
  }
  return result;
}

ParameterSet with_epg_fitted_tongue(const ParameterSet& set, const EpgFitResult& result, const TongueFitInputs& inputs) {
  TongueFitResult as_tongue;
  as_tongue.parameters = result.parameters;
  as_tongue.indices = result.indices;
  as_tongue.interrupted = result.interrupted;
  for (const PhonemeEpgFit& f : result.phonemes) {
    PhonemeTongueFit p;
    p.phoneme = f.phoneme;
    p.after = f.after;
    as_tongue.phonemes.push_back(p);
  }
  return with_fitted_tongue(set, as_tongue, inputs);
}

nlohmann::ordered_json epg_fit_json(const EpgFitResult& r, const TongueFitInputs& inputs) {
  nlohmann::ordered_json doc = tongue_fit_header_json(inputs);
  doc["data"] = "epg";
  doc["parameters"] = r.parameters;
  doc["interrupted"] = r.interrupted;
  std::vector<std::string> names;
  for (const epg::ElectrodeId& id : r.electrodes) names.push_back(id.name());
  doc["electrodes"] = names;
  const auto bits = [](const std::vector<bool>& v) {
    std::string s;
    for (bool b : v) s += b ? '1' : '0';
    return s;
  };
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const PhonemeEpgFit& f : r.phonemes) {
    nlohmann::ordered_json e;
    e["phoneme"] = std::string(arpabet(f.phoneme));
    e["source"] = f.source;
    e["dice_before"] = f.dice_before;
    e["dice_after"] = f.dice_after;
    e["iterations"] = f.iterations;
    e["target"] = bits(f.target);
    e["contacts_before"] = bits(f.contacts_before);
    e["contacts_after"] = bits(f.contacts_after);
    nlohmann::ordered_json params;
    for (std::size_t m = 0; m < r.parameters.size(); ++m) params[r.parameters[m]] = {{"before", f.before[m]}, {"after", f.after[m]}};
    e["parameters"] = params;
    list.push_back(e);
  }
  doc["phonemes"] = list;
  return doc;
}

}  // namespace vl::training
