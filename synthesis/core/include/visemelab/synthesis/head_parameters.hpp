// The control parameters the canonical head (synthesis/head) understands, in the head's order,
// with the unit in which it reads each value.
//
// Units follow the mechanism (seed sections 1-2; synthesis/head/src/fields.cpp): the jaw
// rotates by `deg` about its pivot; translations (jaw thrust, mouth width, lip raising, lip
// protrusion, the tongue's control points) move `mm`; patch morphs (rounding, retraction, tuck,
// roll, cheek hollow, philtrum indent, tongue dorsum bunching, velum opening) blend a shape by a
// `fraction` (0 = rest, 1 = full shape). The tongue parameters move B-spline control points of the
// tongue surface (seed section 4.2); the ranges in comments are the bundled sets'. The parameter-set
// loader refuses a set that declares another unit for one of these (e.g. `rad` for
// jaw_rotation: the head would turn it by the wrong factor); the head takes its names from here.
//
//   if (const vl::HeadParameter* p = vl::find_head_parameter("jaw_rotation")) use(p->unit);  // "deg"
//
// Sides (seed section 5, Figure 13): a parameter marked `sided` may be given to the head as two
// parameters, `<name>_left` and `<name>_right` (the head's own left, x > 0, and right), instead
// of `<name>`; the head then moves each side by its own value and blends the two near the midline
// (synthesis/head: HeadOptions::midline_blend_mm). The jaw (one rigid mandible), the philtrum
// (on the midline), the tongue and the velum have one value.
//   vl::HeadParameterMatch m = vl::match_head_parameter("upper_lip_raise_left");  // m.side == Side::Left
#pragma once
#include <array>
#include <string_view>
#include <utility>

namespace vl {

struct HeadParameter {
  std::string_view name;
  std::string_view unit;  ///< "deg", "mm" or "fraction"
  bool sided = false;     ///< may be given per side, as <name>_left and <name>_right
};

inline constexpr std::array<HeadParameter, 22> kHeadParameters{{
    {"jaw_rotation", "deg"},
    {"jaw_thrust", "mm"},
    {"mouth_width", "mm", true},
    {"lip_protrusion", "mm", true},
    {"lip_rounding", "fraction", true},
    {"lip_retraction", "fraction", true},
    {"upper_lip_raise", "mm", true},
    {"lower_lip_raise", "mm", true},
    {"lower_lip_tuck", "fraction", true},
    {"lower_lip_roll", "fraction", true},
    {"cheek_hollow", "fraction", true},
    {"philtrum_indent", "fraction"},
    {"tongue_tip_height", "mm"},
    {"tongue_tip_advance", "mm"},
    {"tongue_body_height", "mm"},
    {"tongue_body_advance", "mm"},
    // The tongue's B-spline shape controls (synthesis/head/src/tongue.cpp; docs/formats.md):
    {"tongue_tip_width", "mm"},      ///< front coronal section's full width, + wider (-8..4)
    {"tongue_groove", "mm"},         ///< central groove depth along the front and middle (0..6)
    {"tongue_sides_height", "mm"},   ///< lateral margins up (+, to the upper molars) or down (-, /l/) (-6..8)
    {"tongue_root_advance", "mm"},   ///< root and pharyngeal surface forward (+) or back (-) (-8..6)
    {"tongue_dorsum_bunch", "fraction"},  ///< 1 = dorsum fully bunched: shortened and heaped up (0..1)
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

enum class Side : unsigned char { Both, Left, Right };

/// A set parameter's name read as the head's: `<name>` (Side::Both), or `<name>_left` /
/// `<name>_right` of a sided parameter. parameter is nullptr for a name the head does not know.
struct HeadParameterMatch {
  const HeadParameter* parameter = nullptr;
  Side side = Side::Both;
};
constexpr HeadParameterMatch match_head_parameter(std::string_view name) {
  if (const HeadParameter* p = find_head_parameter(name)) return {p, Side::Both};
  for (const auto& [suffix, side] : {std::pair<std::string_view, Side>{"_left", Side::Left}, {"_right", Side::Right}})
    if (name.size() > suffix.size() && name.substr(name.size() - suffix.size()) == suffix)
      if (const HeadParameter* p = find_head_parameter(name.substr(0, name.size() - suffix.size())); p && p->sided) return {p, side};
  return {};
}

}  // namespace vl
