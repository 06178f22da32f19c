// The Cohen & Massaro (1993) dominance function as a template, so that the synthesis engine
// (double) and the Ceres fits in training/ (ceres::Jet) evaluate the one pinned formula:
//   D(t) = alpha * exp(-theta * |peak - t|^c),  theta = theta_anticipatory if t < peak,
//                                               theta_carryover otherwise.
// log_dominance returns log D, which is what the engine sums (after subtracting the maximum)
// so that far-away segments underflow gracefully instead of turning 0/0 into NaN.
#pragma once
#include <cmath>

namespace vl {

template <typename T>
T log_dominance(const T& alpha, const T& theta_anticipatory, const T& theta_carryover, const T& c,
                const T& peak_s, double t_s) {
  using std::exp;
  using std::log;
  using std::pow;
  const T tau = peak_s - T(t_s);  // > 0 before the peak: the anticipatory side
  const bool before_peak = tau > T(0);
  const T distance = before_peak ? tau : -tau;
  const T theta = before_peak ? theta_anticipatory : theta_carryover;
  // |tau|^c with |tau| = 0 has derivative trouble for c < 1; exp(c log x) is undefined at 0.
  const T powered = distance > T(0) ? pow(distance, c) : T(0);
  return log(alpha) - theta * powered;
}

}  // namespace vl
