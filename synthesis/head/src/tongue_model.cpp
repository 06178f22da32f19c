// vl::head::TongueModel (tongue_model.hpp): the tongue's part of Head::deform, differentiated.
#include "visemelab/head/tongue_model.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include <glm/geometric.hpp>

#include "head_impl.hpp"

namespace vl::head {

TongueModel::TongueModel(const Head& head) {
  const Head::Impl& im = head.impl();
  const Range r = im.part_vertices[static_cast<std::size_t>(Part::Tongue)];
  first_ = r.begin;
  value_count_ = im.set_to_param.size();
  // Param -> set index (a term whose parameter the set does not have stays at 0: not kept).
  std::vector<int> set_index_of(kParamCount, -1);
  for (std::size_t k = 0; k < im.set_to_param.size(); ++k) set_index_of[static_cast<std::size_t>(im.set_to_param[k])] = static_cast<int>(k);
  jaw_index_ = set_index_of[static_cast<std::size_t>(Param::JawRotation)];
  pivot_mm_ = glm::dvec3(im.anatomy.jaw_pivot_mm);
  term_start_.push_back(0);
  for (std::uint32_t i = r.begin; i < r.end; ++i) {
    rest_mm_.emplace_back(im.base.positions_mm[i]);
    jaw_weight_.push_back(im.jaw_weight[i]);
    for (std::uint32_t k = im.row_start[i]; k < im.row_start[i + 1]; ++k) {
      const int s = set_index_of[im.entries[k].param];
      if (s >= 0) terms_.push_back({static_cast<std::uint16_t>(s), glm::dvec3(im.entries[k].vector)});
    }
    term_start_.push_back(static_cast<std::uint32_t>(terms_.size()));
  }
  for (std::uint32_t v : head.tongue_triangle_indices()) triangles_.push_back(v - first_);
}

void TongueModel::evaluate(std::span<const double> values, std::vector<glm::dvec3>& positions) const {
  std::vector<glm::dvec3> none;
  evaluate(values, {}, positions, none);
}

void TongueModel::evaluate(std::span<const double> values, std::span<const std::size_t> params,
                           std::vector<glm::dvec3>& positions, std::vector<glm::dvec3>& jacobian) const {
  if (values.size() != value_count_)
    throw std::invalid_argument("TongueModel: " + std::to_string(values.size()) + " values for a set of " + std::to_string(value_count_));
  const std::size_t m = params.size();
  // Column of each set index among params (-1: not differentiated).
  std::vector<int> column(value_count_, -1);
  for (std::size_t c = 0; c < m; ++c) {
    if (params[c] >= value_count_) throw std::invalid_argument("TongueModel: parameter index " + std::to_string(params[c]) + " out of range");
    column[params[c]] = static_cast<int>(c);
  }
  const double angle = jaw_index_ >= 0 ? values[static_cast<std::size_t>(jaw_index_)] * std::numbers::pi / 180.0 : 0.0;
  const double c = std::cos(angle), s = std::sin(angle);
  const int jaw_column = jaw_index_ >= 0 ? column[static_cast<std::size_t>(jaw_index_)] : -1;
  const std::size_t n = rest_mm_.size();
  positions.resize(n);
  jacobian.assign(n * m, glm::dvec3(0.0));
  for (std::size_t i = 0; i < n; ++i) {
    glm::dvec3 p = rest_mm_[i];
    for (std::uint32_t k = term_start_[i]; k < term_start_[i + 1]; ++k) p += values[terms_[k].set_index] * terms_[k].vector;
    // The jaw blend p' = p + w (R (p - pivot) + pivot - p), R the rotation about the x axis by
    // the jaw angle as in Head::Impl::deformed_vertex: linear in p, so
    // d p' / d value = (I + w (R - I)) vector, and d p' / d angle = w dR/dangle (p - pivot).
    const double w = jaw_weight_[i];
    auto blend = [&](const glm::dvec3& v) {  // (I + w (R - I)) applied to a vector (no pivot)
      const glm::dvec3 rv(v.x, v.y * c - v.z * s, v.y * s + v.z * c);
      return v + w * (rv - v);
    };
    const glm::dvec3 q = p - pivot_mm_;
    positions[i] = pivot_mm_ + blend(q);
    if (m == 0) continue;
    for (std::uint32_t k = term_start_[i]; k < term_start_[i + 1]; ++k) {
      const int col = column[terms_[k].set_index];
      if (col >= 0) jacobian[i * m + static_cast<std::size_t>(col)] += blend(terms_[k].vector);
    }
    if (jaw_column >= 0 && w != 0.0) {
      const double deg = std::numbers::pi / 180.0;
      jacobian[i * m + static_cast<std::size_t>(jaw_column)] += w * deg * glm::dvec3(0.0, -q.y * s - q.z * c, q.y * c - q.z * s);
    }
  }
}

double closed_volume_mm3(std::span<const glm::dvec3> p, std::span<const std::uint32_t> tri, std::vector<glm::dvec3>* gradient) {
  double v = 0.0;
  if (gradient) gradient->assign(p.size(), glm::dvec3(0.0));
  for (std::size_t k = 0; k + 2 < tri.size(); k += 3) {
    const glm::dvec3 &a = p[tri[k]], &b = p[tri[k + 1]], &c = p[tri[k + 2]];
    v += glm::dot(a, glm::cross(b, c));
    if (gradient) {
      (*gradient)[tri[k]] += glm::cross(b, c) / 6.0;
      (*gradient)[tri[k + 1]] += glm::cross(c, a) / 6.0;
      (*gradient)[tri[k + 2]] += glm::cross(a, b) / 6.0;
    }
  }
  return v / 6.0;
}

}  // namespace vl::head
