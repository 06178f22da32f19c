// How the head looks: a colour and a Blinn-Phong specular term per material, a key and a fill
// light fixed relative to the camera (so every view is lit the same way), and the background.
//
// Colours are sRGB (0..1) as one would pick them; the shader lights in linear space and writes
// sRGB. Interior materials (teeth, tongue, gums, cavity) are darkened with depth behind the
// lips, a cheap stand-in for the occlusion of the mouth, so an open mouth reads as dark inside.
//
//   vl::render::Appearance look = vl::render::default_appearance();
//   look.material(vl::head::Material::Lips).colour_srgb = {0.75f, 0.36f, 0.38f};
#pragma once
#include <array>
#include <cstddef>

#include <glm/vec3.hpp>

#include "visemelab/head/head.hpp"

namespace vl::render {

struct MaterialLook {
  glm::vec3 colour_srgb{0.8f};
  float specular = 0.1f;    ///< strength of the highlight (0..1)
  float shininess = 20.0f;  ///< Blinn-Phong exponent
};

struct Light {
  glm::vec3 direction_camera{0.0f, 0.0f, 1.0f};  ///< towards the light, camera axes (x right, y up, z back)
  glm::vec3 colour{1.0f};                        ///< linear intensity
};

/// Where the Blinn-Phong model is evaluated (see head_renderer.cpp for the trade-off).
enum class Lighting { PerVertex, PerFragment };

inline constexpr std::size_t kMaterialCount = static_cast<std::size_t>(head::Material::Count);

struct Appearance {
  std::array<MaterialLook, kMaterialCount> materials{};
  Light key, fill;
  glm::vec3 ambient{0.1f};
  glm::vec3 background_srgb{0.55f, 0.62f, 0.70f};  ///< neutral grey-blue
  float interior_depth_mm = 45.0f;
  Lighting lighting = Lighting::PerVertex;  ///< interior surfaces reach their darkest this far behind the lips
  /// Cutaway section caps: a cut part's face is filled flat (unlit) with its material's colour
  /// times this, a slightly darker tone of the same tissue, as in a textbook section.
  float section_shade = 0.8f;

  MaterialLook& material(head::Material m) { return materials[static_cast<std::size_t>(m)]; }
  const MaterialLook& material(head::Material m) const { return materials[static_cast<std::size_t>(m)]; }
};

Appearance default_appearance();

/// The flat sRGB colour of material m's section in the cutaway: section_shade times its colour;
/// the cavity (the inside of the skin's mouth pocket) is cut as the skin it lines.
glm::vec3 section_colour_srgb(const Appearance& appearance, head::Material m);

}  // namespace vl::render
