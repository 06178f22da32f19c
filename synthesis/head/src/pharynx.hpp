// The posterior pharyngeal wall: the back of the nasopharynx and oropharynx with enough of the
// lateral walls to read as a tube in the mid-sagittal cutaway. It is part of the skull (no
// parameter moves it); velum_opening 0 means the velum raised against it (velopharyngeal
// closure, seed section 4.1, Figure 4), so the wall is where the raised velum (palate.hpp)
// reaches: its anterior surface touches the raised velum's upper surface at about the palatal
// plane, and the nasopharyngeal depth PNS-PPW follows (head_test measures it).
#pragma once

namespace vl::head {

/// Typical adult values: round numbers inside the ranges the cited kinds of study report (the
/// sources are named per field for where to check; their tables were not copied here).
/// head_test (head_pharynx.*) measures the wall on the mesh.
struct PharynxDimensions {
  /// Sagittal depth of the nasopharynx from the posterior nasal spine (PNS) to the posterior
  /// pharyngeal wall along the palatal plane: ~20-30 mm on adult lateral cephalograms (larger
  /// in men; e.g. Linder-Aronson's PNS-ad measures, McNamara's upper pharyngeal width is the
  /// narrowest part lower down). Not a placement input: the wall stands where the raised velum
  /// reaches (pharynx.cpp); head_test checks the resulting depth against this range.
  double expected_depth_min_mm = 20.0, expected_depth_max_mm = 32.0;
  /// Height of the wall above the palatal plane, up to where the posterior-superior wall turns
  /// forward into the roof under the sphenoid: the nasopharynx is ~15-20 mm high on lateral
  /// cephalograms (PNS to the basisphenoid).
  double nasopharynx_height_mm = 18.0;
  /// The posterior-superior wall (over the adenoid pad and the basiocciput) curves forward into
  /// the roof: radius of that curve in the sagittal plane.
  double roof_radius_mm = 26.0;
  /// The oropharynx below the palatal plane, from the velum down past the tongue base to about
  /// the tip of the epiglottis: ~40-45 mm on lateral cephalograms (palatal plane to the
  /// epiglottis tip; C2-C3 level).
  double oropharynx_length_mm = 45.0;
  /// The oropharyngeal wall runs down along the cervical spine, leaning slightly forward in
  /// natural head posture (the prevertebral line to the true vertical: ~0-5 deg).
  double oropharynx_slope_deg = 2.0;
  /// Transverse half-width of the lumen between the lateral walls: the pharyngeal airway is
  /// ~25-35 mm wide behind the velum on axial CT/MRI (wider than the velum, which closes the
  /// port against the posterior wall and the lateral walls' medial bulge).
  double lumen_half_width_mm = 17.0;
  /// How far the lateral walls reach forward from the posterior wall (they turn into the
  /// palatopharyngeal folds and the faucial pillars): enough to read as a tube in the cutaway.
  double lateral_depth_mm = 12.0;
  /// The lateral walls fade to 15 % of that depth over this length at the top and the bottom.
  double end_taper_mm = 10.0;
  /// Soft-tissue thickness of the posterior wall (mucosa, constrictor muscles, prevertebral
  /// tissue): ~3-7 mm at C2 on adult lateral cephalograms (retropharyngeal soft-tissue width).
  double thickness_mm = 5.0;
};

inline constexpr PharynxDimensions kPharynx{};

}  // namespace vl::head
