// One Levenberg-Marquardt solve of a single parameter block inside the parameters' ranges, for
// the tongue fits (tongue_fit.cpp, tongue_epg_fit.cpp): Ceres with dense QR on one thread, a
// stop flag (Ctrl-C) that ends the solve at the next iteration keeping the best step so far.
// Internal to vl_training.
#pragma once
#include <atomic>
#include <span>
#include <vector>

#include <ceres/ceres.h>

#include "visemelab/synthesis/parameter_set.hpp"

namespace vl::training {

struct BoundedSolve {
  int iterations = 0;
  bool stopped = false;  ///< the stop flag ended it
};

/// Minimises `cost` (owned by the call; `loss` too, may be null) over x, whose entries are the
/// set parameters `indices`, each held in [min, max]. `tolerance` > 0 sets Ceres's function and
/// parameter tolerances (0: Ceres's defaults).
inline BoundedSolve solve_bounded(ceres::CostFunction* cost, ceres::LossFunction* loss, std::vector<double>& x, const ParameterSet& set,
                                  std::span<const std::size_t> indices, int max_iterations, const std::atomic<bool>* stop,
                                  double tolerance = 0.0) {
  class StopOnFlag : public ceres::IterationCallback {
   public:
    explicit StopOnFlag(const std::atomic<bool>* flag) : flag_(flag) {}
    ceres::CallbackReturnType operator()(const ceres::IterationSummary&) override {
      if (flag_ && flag_->load()) {
        stopped = true;
        return ceres::SOLVER_TERMINATE_SUCCESSFULLY;
      }
      return ceres::SOLVER_CONTINUE;
    }
    bool stopped = false;

   private:
    const std::atomic<bool>* flag_;
  };
  ceres::Problem problem;
  problem.AddResidualBlock(cost, loss, x.data());
  const std::vector<ParameterSpec>& specs = set.parameters();
  for (std::size_t m = 0; m < indices.size(); ++m) {
    problem.SetParameterLowerBound(x.data(), static_cast<int>(m), specs[indices[m]].min);
    problem.SetParameterUpperBound(x.data(), static_cast<int>(m), specs[indices[m]].max);
  }
  ceres::Solver::Options so;
  so.max_num_iterations = max_iterations;
  so.linear_solver_type = ceres::DENSE_QR;
  if (tolerance > 0.0) so.function_tolerance = so.parameter_tolerance = tolerance;
  so.num_threads = 1;
  StopOnFlag on_flag(stop);
  so.callbacks.push_back(&on_flag);
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  return {static_cast<int>(summary.iterations.size()), on_flag.stopped};
}

}  // namespace vl::training
