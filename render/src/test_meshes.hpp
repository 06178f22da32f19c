// A stand-in head for the renderer's own tests: a UV sphere in head coordinates (mouth at the
// origin) with lip and eye patches, so the drawing path is tested without vl_head.
#pragma once
#include "visemelab/head/head.hpp"
#include "visemelab/render/camera.hpp"

namespace vl::render::testing {

head::HeadMesh sphere_head(int rings = 48, int segments = 64);
FaceLandmarks sphere_head_landmarks();

}  // namespace vl::render::testing
