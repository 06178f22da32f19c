// Pictures of a tongue fit, per phoneme, for a phonetician to check (seed Figure 8): the head's
// mid-sagittal section (palate, teeth) with the model tongue's midline before and after the fit,
// the measured points near the midline, the rays from the fit's origin through them, and each
// point's error along its ray (from the point to where its ray meets the model) before and after.
// Drawn with cairo, as PNG and SVG: DIR/<phoneme>.png, DIR/<phoneme>.svg. For 3-D data (surfaces)
// also DIR/<phoneme>_surface.png/.svg (seed Figure 10): the model tongue before and after, shaded,
// from above-front-left, with the left half's measured points and their error vectors.
//
//   auto result = vl::training::fit_tongue(head, set, observations, {});
//   vl::training::write_tongue_fit_figures("fit/", head, set, observations, result);
#pragma once
#include <filesystem>
#include <vector>

#include "visemelab/head/head.hpp"
#include "visemelab/training/tongue_fit.hpp"

namespace vl::training {

/// Points within this distance of the mid-sagittal plane are drawn (a surface's midline strip).
inline constexpr double kFigureMidlineStrip_mm = 2.5;

/// Writes both files per fitted phoneme; creates `dir`. Throws InputError naming a file that
/// cannot be written.
void write_tongue_fit_figures(const std::filesystem::path& dir, const head::Head& head, const ParameterSet& set,
                              const std::vector<TongueObservation>& observations, const TongueFitResult& result);

}  // namespace vl::training
