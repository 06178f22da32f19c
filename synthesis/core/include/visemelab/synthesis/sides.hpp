// A parameter set given per side (seed sections 5 and 7: an asymmetric talker, and the two-sided
// stage-1 fit with one jaw and the other parameters per side): the head's sided parameters
// (head_parameters.hpp) replaced by <name>_left and <name>_right, both with the definitions the
// one parameter had, so the new set moves the head exactly as the old one until the sides are
// fitted or edited apart (docs/formats.md, "Sides").
//
//   vl::ParameterSet two = vl::with_sides(vl::ParameterSet::load("baseline.json"));
//   two.index_of("upper_lip_raise_left");   // set
#pragma once
#include <string>
#include <vector>

#include "visemelab/synthesis/parameter_set.hpp"

namespace vl {

/// `set` with each parameter of `names` (empty: every sided head parameter the set has in its
/// symmetric form) given per side: in `parameters`, in every phoneme's definitions, offglides
/// and contexts, in the set's order (<name>_left then <name>_right where <name> was). Named
/// "<name>-sides". Throws OptionError("sides", ...) naming a parameter that is not in the set or
/// that the head cannot give per side.
ParameterSet with_sides(const ParameterSet& set, const std::vector<std::string>& names = {});

}  // namespace vl
