// The tongue as a differentiable function of a parameter set's values, for fitting the model's
// tongue to measured ones (training: fit-tongue, seed sections 4.4-4.5).
//
// What it gives: the tongue's vertices exactly as Head::deform computes them before the
// collision pass (linear field terms, then the jaw's rotation about its pivot), in double
// precision, and their exact derivatives with respect to chosen parameters. The deformation is
// linear in every parameter but jaw_rotation (docs/architecture.md, "Parameter fields"), so the
// derivative of vertex i with respect to a parameter is its field vector carried through the
// jaw blend, and with respect to jaw_rotation the derivative of the blend.
//
//   vl::head::TongueModel tongue(head);
//   std::vector<glm::dvec3> p, dp;
//   tongue.evaluate(values, {tip_height_index, body_height_index}, p, dp);  // dp[i * 2 + m]
//   double v = vl::head::closed_volume_mm3(p, tongue.triangles());
#pragma once
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "visemelab/head/head.hpp"

namespace vl::head {

class TongueModel {
 public:
  /// Keeps what it needs of `head` (the tongue's rest positions, field terms and jaw weights):
  /// the model does not refer to the head afterwards.
  explicit TongueModel(const Head& head);

  std::size_t vertex_count() const { return rest_mm_.size(); }
  /// The tongue's triangles, 3 indices each into the model's vertices (0..vertex_count()-1),
  /// counter-clockwise seen from outside.
  const std::vector<std::uint32_t>& triangles() const { return triangles_; }
  /// The head's vertex index of model vertex 0 (the tongue's vertices are consecutive).
  std::uint32_t first_head_vertex() const { return first_; }

  /// Positions (mm) for `values` (the set's parameters in set order, as Head::deform takes
  /// them). With `params` (set indices, each < values.size()), also the derivatives:
  /// jacobian[i * params.size() + m] = d position_i / d values[params[m]] (mm per unit).
  /// Throws std::invalid_argument when values has the wrong size or a param is out of range.
  void evaluate(std::span<const double> values, std::span<const std::size_t> params, std::vector<glm::dvec3>& positions,
                std::vector<glm::dvec3>& jacobian) const;
  void evaluate(std::span<const double> values, std::vector<glm::dvec3>& positions) const;

 private:
  struct Term {
    std::uint16_t set_index;  ///< which value drives it
    glm::dvec3 vector;        ///< mm per unit of that value
  };
  std::vector<glm::dvec3> rest_mm_;
  std::vector<std::uint32_t> term_start_;  ///< CSR rows into terms_
  std::vector<Term> terms_;
  std::vector<double> jaw_weight_;
  std::vector<std::uint32_t> triangles_;
  glm::dvec3 pivot_mm_{0.0};
  std::size_t value_count_ = 0;
  std::ptrdiff_t jaw_index_ = -1;  ///< set index of jaw_rotation, -1 if the set has none
  std::uint32_t first_ = 0;
};

/// Volume (mm^3) of a closed triangle surface by the divergence theorem, 1/6 sum a . (b x c),
/// and optionally its gradient with respect to every vertex (1/6 sum over a vertex's triangles
/// of the cross product of the other two corners, in their counter-clockwise order).
double closed_volume_mm3(std::span<const glm::dvec3> positions, std::span<const std::uint32_t> triangles,
                         std::vector<glm::dvec3>* gradient = nullptr);

}  // namespace vl::head
