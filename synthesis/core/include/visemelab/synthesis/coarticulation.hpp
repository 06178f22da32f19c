// Coarticulation models: segments + parameter set -> control-parameter tracks.
//
// CohenMassaro (pinned; Cohen & Massaro 1993, seed section 1): for segment s and parameter p,
//   peak_s  = (start + end)/2 + peak_offset_s
//   D_sp(t) = alpha * exp(-theta * |peak_s - t|^c),  theta = theta_anticipatory if t < peak_s,
//                                                     theta_carryover otherwise
//   F_p(t)  = sum_s D_sp(t) T_sp / sum_s D_sp(t)   over every segment, silences included.
// When the set has context definitions, segment s followed by n uses the "s+n" definition for
// the parameters it lists.
//
// Ogival (the seed's dashed baseline of Figure 1): cosine interpolation between successive
// segment targets placed at segment centres, held flat before the first and after the last.
//
//   auto model = vl::make_coarticulation_model("cohen-massaro");
//   vl::Tracks t = model->evaluate(set, segments, vl::frame_times(segments.back().end_s, 100));
#pragma once
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "visemelab/synthesis/parameter_set.hpp"
#include "visemelab/synthesis/segments.hpp"
#include "visemelab/synthesis/tracks.hpp"

namespace vl {

class CoarticulationModel {
 public:
  virtual ~CoarticulationModel() = default;
  virtual std::string name() const = 0;
  /// Values of every parameter of `set` at each time. Never NaN; always within [min, max].
  virtual Tracks evaluate(const ParameterSet& set, const Segments& segments,
                          std::span<const double> times_s) const = 0;
};

/// "cohen-massaro" or "ogival"; throws InputError("--model", ...) for another name.
std::unique_ptr<CoarticulationModel> make_coarticulation_model(const std::string& name);
std::vector<std::string> coarticulation_model_names();

/// The resolved definition of each segment for each parameter (context definitions applied):
/// [segment][parameter]. Shared by the models and by training.
std::vector<std::vector<Definition>> resolve_definitions(const ParameterSet& set, const Segments& segments);

/// Cohen–Massaro value of one parameter at one time from resolved definitions (the pinned
/// formula, evaluated stably: dominances are scaled by their maximum before summing).
double cohen_massaro_value(const std::vector<std::vector<Definition>>& defs, const Segments& segments,
                           std::size_t parameter, double t_s);

}  // namespace vl
