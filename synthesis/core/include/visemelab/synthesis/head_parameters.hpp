// The control parameters the canonical head (synthesis/head) understands, in the head's order,
// with the unit in which it reads each value.
//
// Units follow the mechanism (seed sections 1-2; synthesis/head/src/fields.cpp): the jaw
// rotates by `deg` about its pivot; translations (jaw thrust, mouth width, lip raising, lip
// protrusion, tongue) move `mm`; patch morphs (rounding, retraction, tuck, roll, cheek hollow,
// philtrum indent, velum opening) blend a shape by a `fraction` (0 = rest, 1 = full shape). The parameter-set
// loader refuses a set that declares another unit for one of these (e.g. `rad` for
// jaw_rotation: the head would turn it by the wrong factor); the head takes its names from here.
//
//   if (const vl::HeadParameter* p = vl::find_head_parameter("jaw_rotation")) use(p->unit);  // "deg"
#pragma once
#include <array>
#include <string_view>

namespace vl {

struct HeadParameter {
  std::string_view name;
  std::string_view unit;  ///< "deg", "mm" or "fraction"
};

inline constexpr std::array<HeadParameter, 17> kHeadParameters{{
    {"jaw_rotation", "deg"},
    {"jaw_thrust", "mm"},
    {"mouth_width", "mm"},
    {"lip_protrusion", "mm"},
    {"lip_rounding", "fraction"},
    {"lip_retraction", "fraction"},
    {"upper_lip_raise", "mm"},
    {"lower_lip_raise", "mm"},
    {"lower_lip_tuck", "fraction"},
    {"lower_lip_roll", "fraction"},
    {"cheek_hollow", "fraction"},
    {"philtrum_indent", "fraction"},
    {"tongue_tip_height", "mm"},
    {"tongue_tip_advance", "mm"},
    {"tongue_body_height", "mm"},
    {"tongue_body_advance", "mm"},
    // Velum (soft palate): 0 = raised against the pharyngeal wall (velopharyngeal port closed,
    // oral sounds), 1 = lowered (port open, nasals); a patch morph between the two shapes.
    {"velum_opening", "fraction"},
}};

/// The head's parameter of this name, or nullptr.
constexpr const HeadParameter* find_head_parameter(std::string_view name) {
  for (const HeadParameter& p : kHeadParameters)
    if (p.name == name) return &p;
  return nullptr;
}

}  // namespace vl
