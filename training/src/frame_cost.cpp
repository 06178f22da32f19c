// Stage-2 cost functions (see frame_cost.hpp for the formula and why there are two).
#include "visemelab/training/frame_cost.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <ceres/dynamic_autodiff_cost_function.h>
#include <ceres/jet.h>

#include "visemelab/synthesis/dominance.hpp"

namespace vl::training {

SlotBlock to_block(const Definition& d) {
  return {d.target, std::log(d.alpha), std::log(d.theta_anticipatory), std::log(d.theta_carryover), std::log(d.c), d.peak_offset_s};
}

Definition from_block(const SlotBlock& b) {
  Definition d;
  d.target = b[kTarget];
  d.alpha = std::exp(b[kLogAlpha]);
  d.theta_anticipatory = std::exp(b[kLogThetaAnticipatory]);
  d.theta_carryover = std::exp(b[kLogThetaCarryover]);
  d.c = std::exp(b[kLogC]);
  d.peak_offset_s = b[kPeakOffset];
  return d;
}

namespace {

inline double scalar_part(double x) { return x; }
template <typename T, int N>
double scalar_part(const ceres::Jet<T, N>& x) { return x.a; }

// log D of one segment from its block: the pinned formula of dominance.hpp, for any T.
template <typename T>
T term_log_dominance(const T* b, double anchor_s, double t_s) {
  using std::exp;
  return log_dominance<T>(exp(b[kLogAlpha]), exp(b[kLogThetaAnticipatory]), exp(b[kLogThetaCarryover]), exp(b[kLogC]),
                          T(anchor_s) + b[kPeakOffset], t_s);
}

// Weighted mean F(t) for any T. The maximum log D (a constant, not differentiated: it cancels
// between numerator and denominator) is subtracted so that nothing underflows to 0/0.
template <typename T>
T weighted_mean(const UtteranceTerms& u, const T* const* blocks, double t_s) {
  thread_local std::vector<T> log_d;
  log_d.resize(u.terms.size());
  double max_log = -std::numeric_limits<double>::infinity();
  for (std::size_t s = 0; s < u.terms.size(); ++s) {
    log_d[s] = term_log_dominance<T>(blocks[u.terms[s].block], u.terms[s].anchor_s, t_s);
    max_log = std::max(max_log, scalar_part(log_d[s]));
  }
  T num(0.0), den(0.0);
  for (std::size_t s = 0; s < u.terms.size(); ++s) {
    using std::exp;
    const T w = exp(log_d[s] - T(max_log));
    num += w * blocks[u.terms[s].block][kTarget];
    den += w;
  }
  return num / den;
}

class FrameCost final : public ceres::CostFunction {
 public:
  FrameCost(std::shared_ptr<const UtteranceTerms> terms, const FrameObservation& obs) : u_(std::move(terms)), obs_(obs) {
    set_num_residuals(1);
    mutable_parameter_block_sizes()->assign(static_cast<std::size_t>(u_->block_count), kBlockSize);
  }

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    using Jet = ceres::Jet<double, kBlockSize>;
    const std::size_t n = u_->terms.size();
    thread_local std::vector<double> log_d, target;
    thread_local std::vector<std::array<double, kBlockSize>> dlog_d;
    log_d.resize(n);
    target.resize(n);
    dlog_d.resize(n);
    double max_log = -std::numeric_limits<double>::infinity();
    for (std::size_t s = 0; s < n; ++s) {
      const FrameTerm& term = u_->terms[s];
      const double* b = parameters[term.block];
      target[s] = b[kTarget];
      if (jacobians) {
        Jet x[kBlockSize];
        for (int i = 0; i < kBlockSize; ++i) x[i] = Jet(b[i], i);
        const Jet ld = term_log_dominance<Jet>(x, term.anchor_s, obs_.t_s);
        log_d[s] = ld.a;
        for (int i = 0; i < kBlockSize; ++i) dlog_d[s][static_cast<std::size_t>(i)] = ld.v[i];
      } else {
        log_d[s] = term_log_dominance<double>(b, term.anchor_s, obs_.t_s);
      }
      max_log = std::max(max_log, log_d[s]);
    }
    double num = 0.0, den = 0.0;
    for (std::size_t s = 0; s < n; ++s) {
      log_d[s] = std::exp(log_d[s] - max_log);  // now the scaled weight w_s
      num += log_d[s] * target[s];
      den += log_d[s];
    }
    const double f = num / den;
    residuals[0] = (f - obs_.measured) * obs_.inverse_range;
    if (!jacobians) return true;
    for (int j = 0; j < u_->block_count; ++j)
      if (jacobians[j]) std::fill(jacobians[j], jacobians[j] + kBlockSize, 0.0);
    for (std::size_t s = 0; s < n; ++s) {
      double* jac = jacobians[u_->terms[s].block];
      if (!jac) continue;
      const double g = log_d[s] / den * obs_.inverse_range;  // (w_s / W) / range
      jac[kTarget] += g;
      const double spread = g * (target[s] - f);
      for (int i = 1; i < kBlockSize; ++i) jac[i] += spread * dlog_d[s][static_cast<std::size_t>(i)];
    }
    return true;
  }

 private:
  std::shared_ptr<const UtteranceTerms> u_;
  FrameObservation obs_;
};

struct ReferenceFunctor {
  std::shared_ptr<const UtteranceTerms> u;
  FrameObservation obs;
  template <typename T>
  bool operator()(T const* const* blocks, T* residual) const {
    residual[0] = (weighted_mean<T>(*u, blocks, obs.t_s) - T(obs.measured)) * obs.inverse_range;
    return true;
  }
};

}  // namespace

std::unique_ptr<ceres::CostFunction> make_frame_cost(std::shared_ptr<const UtteranceTerms> terms, const FrameObservation& obs) {
  return std::make_unique<FrameCost>(std::move(terms), obs);
}

std::unique_ptr<ceres::CostFunction> make_reference_frame_cost(std::shared_ptr<const UtteranceTerms> terms, const FrameObservation& obs) {
  const int blocks = terms->block_count;
  auto cost = std::make_unique<ceres::DynamicAutoDiffCostFunction<ReferenceFunctor, kBlockSize>>(
      new ReferenceFunctor{std::move(terms), obs});
  for (int j = 0; j < blocks; ++j) cost->AddParameterBlock(kBlockSize);
  cost->SetNumResiduals(1);
  return cost;
}

double frame_value(const UtteranceTerms& terms, const double* const* blocks, double t_s) {
  return weighted_mean<double>(terms, blocks, t_s);
}

}  // namespace vl::training
