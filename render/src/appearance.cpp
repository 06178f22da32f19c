#include "visemelab/render/appearance.hpp"

namespace vl::render {

Appearance default_appearance() {
  using head::Material;
  Appearance a;
  a.material(Material::Skin) = {{0.87f, 0.68f, 0.58f}, 0.12f, 18.0f};
  a.material(Material::Lips) = {{0.74f, 0.36f, 0.38f}, 0.25f, 30.0f};    // redder than skin
  a.material(Material::Teeth) = {{0.94f, 0.92f, 0.88f}, 0.40f, 50.0f};   // off-white, glossy
  a.material(Material::Tongue) = {{0.80f, 0.40f, 0.42f}, 0.35f, 40.0f};  // pink-red, wet
  a.material(Material::Cavity) = {{0.10f, 0.03f, 0.04f}, 0.0f, 10.0f};   // very dark
  a.material(Material::EyeWhite) = {{0.92f, 0.91f, 0.88f}, 0.6f, 80.0f};
  a.material(Material::Iris) = {{0.33f, 0.22f, 0.14f}, 0.6f, 80.0f};
  a.material(Material::Pupil) = {{0.03f, 0.03f, 0.03f}, 0.8f, 100.0f};
  a.material(Material::Gums) = {{0.78f, 0.42f, 0.45f}, 0.3f, 40.0f};
  // Hard palate and velum: oral mucosa, a paler, pinker red than the tongue, moist.
  a.material(Material::Palate) = {{0.85f, 0.52f, 0.54f}, 0.3f, 35.0f};
  a.key = {{-0.45f, 0.55f, 0.70f}, {0.95f, 0.93f, 0.88f}};   // upper left, warm
  a.fill = {{0.65f, 0.05f, 0.75f}, {0.30f, 0.32f, 0.36f}};   // right, cool and dim
  a.ambient = {0.14f, 0.14f, 0.16f};
  return a;
}

glm::vec3 section_colour_srgb(const Appearance& appearance, head::Material m) {
  const head::Material tissue = m == head::Material::Cavity ? head::Material::Skin : m;
  return appearance.section_shade * appearance.material(tissue).colour_srgb;
}

}  // namespace vl::render
