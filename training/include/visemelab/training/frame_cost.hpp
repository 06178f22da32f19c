// The stage-2 residual: one measured frame against the pinned Cohen–Massaro value.
//
// A "slot" is one definition being fitted (a phoneme for one parameter, or a context pair
// "s+uw"); it is a Ceres parameter block of kBlockSize doubles:
//   [target, log alpha, log theta_anticipatory, log theta_carryover, log c, peak_offset_s]
// Logs keep alpha, theta and c positive without constraints (issue: alpha > 0, theta > 0).
//
// The residual of a frame at time t with measured value y is (F(t) - y) / (max - min), with
//   F(t) = sum_s D_s(t) T_s / sum_s D_s(t)  over EVERY dominance source of the utterance (one
// per segment, two for a diphthong's offglide parameters; exact, no window), D_s from
// vl::log_dominance (synthesis/dominance.hpp, the one pinned formula).
//
// Two cost functions compute it:
//   - make_frame_cost(): automatic derivatives per dominance term — log_dominance<ceres::Jet<
//     double, 6>> differentiates each segment's log D with respect to its own slot's six
//     numbers — assembled into dF by the exact quotient rule
//       dF = sum_s (D_s / sum D) (dT_s + (T_s - F) dlog D_s).
//     Its cost is O(segments x 6) per frame instead of O(segments x 6 x slots).
//   - make_reference_frame_cost(): ceres::DynamicAutoDiffCostFunction over the whole weighted
//     mean (pure autodiff); used by the tests to check the first one and by the benchmark.
#pragma once
#include <array>
#include <memory>
#include <vector>

#include <ceres/cost_function.h>

#include "visemelab/synthesis/parameter_set.hpp"

namespace vl::training {

inline constexpr int kBlockSize = 6;
enum BlockField : int { kTarget = 0, kLogAlpha = 1, kLogThetaAnticipatory = 2, kLogThetaCarryover = 3, kLogC = 4, kPeakOffset = 5 };

using SlotBlock = std::array<double, kBlockSize>;
SlotBlock to_block(const Definition& d);
Definition from_block(const SlotBlock& b);

/// One dominance source of the utterance as a frame sees it: which of the cost's parameter
/// blocks holds its definition, and its anchor (peak = anchor + peak_offset_s): the segment's
/// centre, or for a diphthong's onset and offglide their fractions of the segment
/// (vl::dominance_sources, coarticulation.hpp).
struct FrameTerm {
  int block = 0;
  double anchor_s = 0.0;
};

/// The terms (all sources of an utterance) and the number of distinct blocks they use; shared
/// by every frame of the utterance.
struct UtteranceTerms {
  std::vector<FrameTerm> terms;
  int block_count = 0;
};

struct FrameObservation {
  double t_s = 0.0;
  double measured = 0.0;
  double inverse_range = 1.0;  ///< 1 / (max - min): residuals in normalised units
};

std::unique_ptr<ceres::CostFunction> make_frame_cost(std::shared_ptr<const UtteranceTerms> terms, const FrameObservation& obs);
std::unique_ptr<ceres::CostFunction> make_reference_frame_cost(std::shared_ptr<const UtteranceTerms> terms, const FrameObservation& obs);

/// F(t) from slot blocks (double), the value both cost functions differentiate.
double frame_value(const UtteranceTerms& terms, const double* const* blocks, double t_s);

}  // namespace vl::training
