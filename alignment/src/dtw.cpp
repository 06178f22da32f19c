#include "visemelab/alignment/dtw.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace vl::align {
namespace {

float distance(const float* x, const float* y, std::size_t dims) {
  float sum = 0.0f;
  for (std::size_t k = 0; k < dims; ++k) {
    const float d = x[k] - y[k];
    sum += d * d;
  }
  return std::sqrt(sum);
}

constexpr double kInf = std::numeric_limits<double>::infinity();

// One step of Sakoe & Chiba's symmetric slope-constrained patterns: from (i - di, j - dj) to
// (i, j) through `di + dj - 1` intermediate cells, the first move diagonal (weight 2), the others
// along one axis (weight 1), so that every step costs as many weights as it advances in i + j.
struct Move {
  int di, dj;
};
// slope 1: the plain symmetric form; 2: P = 1 (slopes 1/2..2); 3: P = 1/2 (slopes 1/3..3).
std::vector<Move> moves_for(int max_slope) {
  if (max_slope <= 1) return {{1, 1}, {1, 0}, {0, 1}};
  std::vector<Move> m{{1, 1}};
  for (int k = 2; k <= max_slope; ++k) {
    m.push_back({1, k});
    m.push_back({k, 1});
  }
  return m;
}

// The cells a move passes through after its start, in order, ending at (i, j), with weights.
template <typename F>
void cells_of(const Move& mv, std::size_t i, std::size_t j, F&& visit) {
  if (mv.di == 0 || mv.dj == 0) {  // the unconstrained form's axis steps
    visit(i, j, 1.0);
    return;
  }
  // Diagonal first, to (i - di + 1, j - dj + 1), then along the longer axis.
  std::size_t ci = i - static_cast<std::size_t>(mv.di) + 1, cj = j - static_cast<std::size_t>(mv.dj) + 1;
  visit(ci, cj, 2.0);
  while (ci < i) visit(++ci, cj, 1.0);
  while (cj < j) visit(ci, ++cj, 1.0);
}

}  // namespace

DtwResult dtw(const Features& a, const Features& b, int max_slope) {
  const std::size_t n = a.frames(), m = b.frames();
  if (n == 0 || m == 0) throw std::invalid_argument("dtw: an empty feature sequence");
  if (a.dims != b.dims) throw std::invalid_argument("dtw: feature dimensions differ");
  std::vector<float> local(n * m);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < m; ++j) local[i * m + j] = distance(a.frame(i), b.frame(j), a.dims);

  const std::vector<Move> moves = moves_for(max_slope);
  std::vector<double> D(n * m, kInf);
  std::vector<std::uint8_t> step(n * m, 0);
  D[0] = 2.0 * local[0];
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < m; ++j) {
      if (i == 0 && j == 0) continue;
      double best = kInf;
      std::uint8_t best_move = 0;
      for (std::size_t k = 0; k < moves.size(); ++k) {
        const Move& mv = moves[k];
        if (i < static_cast<std::size_t>(mv.di) || j < static_cast<std::size_t>(mv.dj)) continue;
        const double from = D[(i - static_cast<std::size_t>(mv.di)) * m + (j - static_cast<std::size_t>(mv.dj))];
        if (from == kInf) continue;
        double cost = from;
        cells_of(mv, i, j, [&](std::size_t ci, std::size_t cj, double w) { cost += w * local[ci * m + cj]; });
        if (cost < best) best = cost, best_move = static_cast<std::uint8_t>(k);  // ties keep the diagonal
      }
      D[i * m + j] = best;
      step[i * m + j] = best_move;
    }
  }
  DtwResult r;
  if (D[n * m - 1] == kInf) {
    r.cost = kInf;
    return r;
  }
  r.cost = D[n * m - 1] / static_cast<double>(n + m);
  std::size_t i = n - 1, j = m - 1;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> reversed;
  while (!(i == 0 && j == 0)) {
    const Move& mv = moves[step[i * m + j]];
    std::vector<std::pair<std::uint32_t, std::uint32_t>> cells;
    cells_of(mv, i, j, [&](std::size_t ci, std::size_t cj, double) {
      cells.emplace_back(static_cast<std::uint32_t>(ci), static_cast<std::uint32_t>(cj));
    });
    reversed.insert(reversed.end(), cells.rbegin(), cells.rend());
    i -= static_cast<std::size_t>(mv.di);
    j -= static_cast<std::size_t>(mv.dj);
  }
  reversed.emplace_back(0, 0);
  r.path.assign(reversed.rbegin(), reversed.rend());
  r.distance_at_b.assign(m, 0.0f);
  std::vector<int> count(m, 0);
  for (const auto& [pi, pj] : r.path) {
    r.distance_at_b[pj] += local[static_cast<std::size_t>(pi) * m + pj];
    ++count[pj];
  }
  for (std::size_t k = 0; k < m; ++k) r.distance_at_b[k] /= static_cast<float>(count[k]);
  return r;
}

}  // namespace vl::align
