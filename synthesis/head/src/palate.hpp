// Hard palate and velum (soft palate): their anatomical dimensions and the palate's oral surface
// as a function of (along, across), shared by the mesh builder (palate.cpp), the public
// accessors Head::palate_point_mm / palate_normal and the tests.
//
// Seed section 4.1 (Figures 3-4): a hard palate above the tongue, with a movable velum in three
// states of opening. The hard palate is part of the skull (no parameter moves it); the velum
// hangs from its back edge and is moved by velum_opening (fields.cpp: a patch morph from the
// raised to the lowered shape).
#pragma once
#include <vector>

#include <glm/vec3.hpp>

namespace vl::head {

/// The upper dental arch's two widths, from which parts.cpp derives the arch curve, and the
/// occlusion from which the lower arch follows. Typical adult values: round numbers inside the
/// ranges that dental-cast studies of arch width report (e.g. Bishara et al. 1997, "Arch width
/// changes from 6 weeks to 45 years of age", Am J Orthod Dentofacial Orthop 111:401-409: the
/// source is named for where to check, its tables were not copied here). head_test (head_teeth.arch_widths_*) measures
/// both widths and the occlusion on the built mesh.
struct DentalArchDimensions {
  /// Maxillary intercanine width between the canines' cusp tips: ~33-36 mm in adults. A
  /// canine's cusp tip is its crown's incisal pole, on the arch curve at the tooth's centre.
  double intercanine_width_mm = 33.0;
  /// Maxillary intermolar width between the first molars' mesiobuccal cusp tips: ~50-54 mm.
  double intermolar_width_mm = 52.0;
  /// Where this head's first molar carries its mesiobuccal cusp tip: a quarter of the crown's
  /// mesio-distal width mesial of its centre (the buccal cusps of an upper first molar are
  /// ~5 mm apart on a ~10 mm crown, their tips ~2.5 mm either side of the buccal groove) and
  /// this far buccal of the crown's centre (the central fossa), on the occlusal surface.
  double molar_cusp_mesial_fraction = 0.25;
  double molar_cusp_buccal_mm = 2.5;
  /// Occlusion (normal, Angle class I), from which the lower arch follows: the lower molars'
  /// and premolars' buccal cusps (molar_cusp_buccal_mm buccal of each lower crown's centre)
  /// rest in the upper central fossae, i.e. under the upper crowns' centre line; the lower
  /// canine stands this much nearer the midline than the upper (its labial face against the
  /// upper canine's lingual face: about half the two crowns' labio-lingual thicknesses near
  /// their tips, giving a lower intercanine width of ~26 mm, as adults have); the lower incisal
  /// edges stand this far behind the upper ones at the midline (the overjet plus the crowns'
  /// thicknesses at their edges).
  double lower_canine_inset_mm = 4.0;
  double lower_incisor_behind_mm = 2.15;
};

/// Typical adult values: round numbers inside the ranges the cited kinds of study report (the
/// sources are named per field for where to check; their tables were not copied here). The
/// widths follow the upper arch (DentalArchDimensions: the palate's rim lies in the upper gums,
/// parts.cpp); head_test (head_palate.*) measures them and every other dimension on the mesh.
struct PalateDimensions {
  /// Palatal depth: height of the midline vault above the occlusal plane at the first molars.
  /// Adults: ~15-20 mm, measured on dental casts from the plane through the first molars'
  /// occlusal surfaces to the raphe (Korkhaus' palatal height; e.g. Eslami Amirabadi et al.
  /// 2018, BMC Oral Health 18:87, permanent dentition).
  double vault_height_mm = 17.0;
  /// Palatal length from the lingual alveolar margin behind the central incisors (orale) to the
  /// hard/soft palate junction at the posterior nasal spine (staphylion): ~45-50 mm in adults
  /// (craniometric palatal length ol-sta, Martin & Saller's Lehrbuch der Anthropologie;
  /// cephalometric ANS-PNS ~50-55 mm includes the premaxilla in front of the incisors).
  double length_mm = 46.0;
  /// Alveolar ridge: the midline rises from the gum line behind the incisors to the vault over
  /// this distance (the steep lingual slope of the premaxilla with the incisive papilla and
  /// rugae, ~12-18 mm on sagittal sections of dental casts), with this exponent on a sine ramp
  /// (< 1: steeper just behind the teeth, as the ridge is).
  double ridge_length_mm = 16.0;
  double ridge_exponent = 0.7;
  /// The vault's cross-section: y = rim + depth * (1 - |across|^p)^q: steep walls from the gum
  /// line (q < 1 gives a vertical tangent at the rim), a rounded roof (the "U" of a normal adult
  /// palate, not the "V" of a narrow high one).
  double vault_p = 2.2, vault_q = 0.55;
  /// The oral surface drops this much from the first molars to the junction (the palatal plane
  /// tilts slightly down at the back on lateral cephalograms).
  double posterior_drop_mm = 2.0;
  /// How far inside the upper gum band (from its lingual surface) the rim lies, so that the gum
  /// covers the seam between the teeth and the palate.
  double rim_inset_mm = 1.2;
  /// Thickness of the shell (the oral mucoperiosteum over the palatine bone: a few mm). Only the
  /// oral surface matters; the top surface closes the part.
  double shell_thickness_mm = 3.0;
};

/// The velum hangs from the palate's back edge. Typical adult values from lateral cephalograms:
/// length from the posterior nasal spine to the uvula tip ~30-35 mm, greatest thickness
/// ~8-10 mm (Subtelny 1957, "A cephalometric study of the growth of the soft palate", Plast
/// Reconstr Surg 19:49-62; Verma et al. 2014, Imaging Sci Dent 44:193-198); uvula ~10 mm long.
/// At rest (nasal breathing) it hangs at ~130 deg to the hard palate; raised for oral speech,
/// the levator pulls it up and back so that its upper surface (the velar knee) meets the
/// posterior pharyngeal wall at about the palatal plane.
struct VelumDimensions {
  double length_mm = 33.0;         ///< along the centreline, junction to uvula tip
  double thickness_mm = 9.0;       ///< greatest thickness (middle third)
  double half_width_mm = 15.0;     ///< behind the junction, narrowing to the uvula
  double uvula_half_width_mm = 4.5;
  double uvula_thickness_mm = 5.5;
  /// Centreline angle (deg, + up, 0 = straight back along the palatal plane) at the keys
  /// t = 0, 0.2, 0.5, 0.75, 1 (t = arc length fraction), raised and lowered.
  double raised_deg[5] = {0.0, 24.0, 14.0, -25.0, -65.0};
  double lowered_deg[5] = {0.0, -40.0, -52.0, -58.0, -62.0};
};

inline constexpr DentalArchDimensions kDentalArch{};
inline constexpr PalateDimensions kPalate{};
inline constexpr VelumDimensions kVelum{};

/// The palate's oral surface, built once from kPalate and the upper gum line.
class PalateShape {
 public:
  PalateShape();
  /// along: 0 at the front (behind the central incisors, at the gum line) .. 1 at the junction;
  /// across: -1 at the rim on the head's right (x < 0) .. 1 on its left (x > 0). Clamped.
  glm::dvec3 oral(double along, double across) const;
  /// Unit normal of the oral surface, pointing down into the mouth.
  glm::dvec3 oral_normal(double along, double across) const;
  /// The rim (gum line) at z: half-width and height.
  void rim(double z, double& half_width, double& y) const;
  double front_z() const { return front_z_; }
  double junction_z() const { return front_z_ - kPalate.length_mm; }
  double occlusal_y() const { return occlusal_y_; }
  double first_molar_z() const { return first_molar_z_; }

 private:
  struct RimSample { double z, x, y; };
  std::vector<RimSample> rim_;  ///< from the midline back along the left gum line (z decreasing)
  double front_z_ = 0.0, occlusal_y_ = 0.0, first_molar_z_ = 0.0;
};

/// The one shape (deterministic; built on first use).
const PalateShape& palate_shape();

}  // namespace vl::head
