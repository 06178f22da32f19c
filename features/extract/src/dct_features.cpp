#include "visemelab/features/dct_features.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace vl::features {
namespace {

// Area weights of a region's `length` pixels for `cells` equal cells: w[c][p].
std::vector<std::vector<double>> area_weights(int length, int cells) {
  std::vector<std::vector<double>> w(cells, std::vector<double>(length, 0.0));
  const double step = static_cast<double>(length) / cells;
  for (int c = 0; c < cells; ++c) {
    const double a = c * step, b = (c + 1) * step;
    for (int p = static_cast<int>(std::floor(a)); p < length && p < b; ++p) {
      const double overlap = std::min<double>(b, p + 1) - std::max<double>(a, p);
      if (overlap > 0) w[c][p] = overlap / step;
    }
  }
  return w;
}

}  // namespace

DctFeatures::DctFeatures() {
  for (int order = 0; order <= kMaxOrder; ++order)
    for (int v = 0; v <= order; ++v) {
      const int u = order - v;
      if (u >= kGridColumns || v >= kGridRows) continue;
      uv_.emplace_back(u, v);
      names_.push_back("dct_" + std::to_string(u) + "_" + std::to_string(v));
    }
  auto basis = [](int n) {
    std::vector<double> b(static_cast<std::size_t>(n) * n);
    for (int k = 0; k < n; ++k)
      for (int x = 0; x < n; ++x)
        b[static_cast<std::size_t>(k) * n + x] = (k == 0 ? std::sqrt(1.0 / n) : std::sqrt(2.0 / n)) *
                                                 std::cos(std::numbers::pi * (2 * x + 1) * k / (2.0 * n));
    return b;
  };
  basis_x_ = basis(kGridColumns);
  basis_y_ = basis(kGridRows);
}

std::string DctFeatures::method() {
  return "grey (BT.601 luma, 0..1) mouth region averaged by area into 32x24 cells; orthonormal 2-D DCT-II; "
         "coefficients u+v<=10 (66), each divided by sqrt(32*24): Euclidean distance = RMS grey difference of the "
         "low-pass mouth regions";
}

std::vector<double> DctFeatures::grid(media::RgbFrameView frame, const MouthRoi& roi) const {
  if (roi.x_px < 0 || roi.y_px < 0 || roi.x_px + roi.width_px > frame.width || roi.y_px + roi.height_px > frame.height ||
      roi.width_px < 1 || roi.height_px < 1)
    throw std::invalid_argument("DctFeatures: the mouth region is not inside the frame");
  const auto wx = area_weights(roi.width_px, kGridColumns);
  const auto wy = area_weights(roi.height_px, kGridRows);
  // Rows of grey pixels averaged horizontally first: rows x kGridColumns.
  std::vector<double> across(static_cast<std::size_t>(roi.height_px) * kGridColumns, 0.0);
  std::vector<double> grey(roi.width_px);
  for (int y = 0; y < roi.height_px; ++y) {
    const std::uint8_t* p = frame.pixels + (static_cast<std::size_t>(roi.y_px + y) * frame.width + roi.x_px) * 3;
    for (int x = 0; x < roi.width_px; ++x, p += 3) grey[x] = (0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2]) / 255.0;
    for (int c = 0; c < kGridColumns; ++c) {
      double s = 0;
      for (int x = 0; x < roi.width_px; ++x) s += wx[c][x] * grey[x];
      across[static_cast<std::size_t>(y) * kGridColumns + c] = s;
    }
  }
  std::vector<double> g(static_cast<std::size_t>(kGridRows) * kGridColumns, 0.0);
  for (int r = 0; r < kGridRows; ++r)
    for (int y = 0; y < roi.height_px; ++y) {
      const double w = wy[r][y];
      if (w == 0) continue;
      for (int c = 0; c < kGridColumns; ++c)
        g[static_cast<std::size_t>(r) * kGridColumns + c] += w * across[static_cast<std::size_t>(y) * kGridColumns + c];
    }
  return g;
}

std::vector<double> DctFeatures::of_grid(const std::vector<double>& g) const {
  const double scale = 1.0 / std::sqrt(static_cast<double>(kGridColumns) * kGridRows);
  std::vector<double> out;
  out.reserve(uv_.size());
  for (const auto& [u, v] : uv_) {
    double s = 0;
    for (int y = 0; y < kGridRows; ++y) {
      double row = 0;
      for (int x = 0; x < kGridColumns; ++x)
        row += basis_x_[static_cast<std::size_t>(u) * kGridColumns + x] * g[static_cast<std::size_t>(y) * kGridColumns + x];
      s += basis_y_[static_cast<std::size_t>(v) * kGridRows + y] * row;
    }
    out.push_back(s * scale);
  }
  return out;
}

std::vector<double> DctFeatures::of(media::RgbFrameView frame, const MouthRoi& roi) const { return of_grid(grid(frame, roi)); }

}  // namespace vl::features
