// The surface picture of a tongue fit (seed Figure 10), drawn by write_tongue_fit_figures for 3-D
// data: BASE.png and BASE.svg. Internal to vl_training.
#pragma once
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "visemelab/head/tongue_model.hpp"

namespace vl::training {

/// The model tongue at `before` and at `after` (set order), side by side, with the measured
/// points of the left half and their error vectors along the rays from `origin`. Throws
/// InputError naming a file that cannot be written.
void write_tongue_surface_figure(const std::filesystem::path& base, const head::TongueModel& model, std::span<const double> before,
                                 std::span<const double> after, const glm::dvec3& origin, const std::vector<glm::dvec3>& points,
                                 const std::string& title, const std::string& legend);

}  // namespace vl::training
