// Weighted edit-distance alignment of espeak's phonemes to a lexicon pronunciation and the
// transfer of espeak's timing onto the lexicon phonemes. Method: see alignment.hpp.
#include "visemelab/speech/alignment.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <utility>

namespace vl {
namespace {

using enum Phoneme;

constexpr double kGapCost = 1.0;
constexpr double kNearCost = 0.5;
constexpr double kSameClassCost = 1.0;
constexpr double kVowelSemivowelCost = 1.5;
constexpr double kOtherCost = 2.0;

// Pairs that espeak-ng (en-us) and CMUdict commonly realise differently for the same word.
constexpr std::array<std::pair<Phoneme, Phoneme>, 22> kNearPairs{{
    {ER, R}, {AH, AA}, {AH, AO}, {AH, UH}, {AH, IH}, {AH, ER}, {AA, AO}, {AA, AE}, {AO, OW},
    {IH, IY}, {IH, EH}, {UH, UW}, {EH, AE}, {EY, EH}, {AW, AO}, {T, D}, {S, Z}, {SH, S},
    {K, G}, {N, NG}, {CH, SH}, {Y, IY},
}};

bool is_semivowel(Phoneme p) { return p == W || p == Y || p == R || p == L; }

enum class Move : std::uint8_t { Diagonal, Delete, Insert };  // Delete: skip a source phoneme

struct Step {
  Move move;
  std::size_t source;  // valid for Diagonal and Delete
  std::size_t target;  // valid for Diagonal and Insert
};

// Fills the DP table and traces back one optimal path (diagonal moves preferred on ties).
std::pair<double, std::vector<Step>> align(const std::vector<Phoneme>& a, const std::vector<Phoneme>& b) {
  const std::size_t n = a.size(), m = b.size();
  std::vector<double> cost((n + 1) * (m + 1), 0.0);
  auto at = [m, &cost](std::size_t i, std::size_t j) -> double& { return cost[i * (m + 1) + j]; };
  for (std::size_t i = 1; i <= n; ++i) at(i, 0) = at(i - 1, 0) + kGapCost;
  for (std::size_t j = 1; j <= m; ++j) at(0, j) = at(0, j - 1) + kGapCost;
  for (std::size_t i = 1; i <= n; ++i)
    for (std::size_t j = 1; j <= m; ++j)
      at(i, j) = std::min({at(i - 1, j - 1) + substitution_cost(a[i - 1], b[j - 1]),
                           at(i - 1, j) + kGapCost, at(i, j - 1) + kGapCost});
  std::vector<Step> path;
  std::size_t i = n, j = m;
  constexpr double eps = 1e-9;
  while (i > 0 || j > 0) {
    if (i > 0 && j > 0 && std::abs(at(i, j) - (at(i - 1, j - 1) + substitution_cost(a[i - 1], b[j - 1]))) < eps) {
      path.push_back({Move::Diagonal, --i, --j});
    } else if (i > 0 && std::abs(at(i, j) - (at(i - 1, j) + kGapCost)) < eps) {
      path.push_back({Move::Delete, --i, 0});
    } else {
      path.push_back({Move::Insert, 0, --j});
    }
  }
  std::reverse(path.begin(), path.end());
  return {at(n, m), path};
}

std::vector<Phoneme> phonemes_of(const std::vector<TimedPhoneme>& timed) {
  std::vector<Phoneme> out;
  for (const auto& t : timed) out.push_back(t.phoneme);
  return out;
}

struct Span {
  double start_s, end_s;
};

}  // namespace

double substitution_cost(Phoneme a, Phoneme b) {
  if (a == b) return 0.0;
  for (const auto& [x, y] : kNearPairs)
    if ((a == x && b == y) || (a == y && b == x)) return kNearCost;
  if (is_vowel(a) == is_vowel(b)) return kSameClassCost;
  if (is_semivowel(a) || is_semivowel(b)) return kVowelSemivowelCost;
  return kOtherCost;
}

double alignment_cost(const std::vector<Phoneme>& source, const std::vector<Phoneme>& target) {
  return align(source, target).first;
}

std::vector<TimedPhoneme> align_timing(const std::vector<TimedPhoneme>& source, const std::vector<Phoneme>& target) {
  if (source.empty()) throw std::invalid_argument("align_timing: no source phonemes");
  if (target.empty()) throw std::invalid_argument("align_timing: empty target pronunciation");
  for (std::size_t k = 1; k < source.size(); ++k)
    if (std::abs(source[k].start_s - source[k - 1].end_s) > 1e-9)
      throw std::invalid_argument("align_timing: source phonemes are not contiguous");

  const auto [cost, path] = align(phonemes_of(source), target);

  // Step 2a: give every source interval to one target phoneme.
  std::vector<std::optional<Span>> span(target.size());
  auto extend = [&span](std::size_t j, const Span& s) {
    if (!span[j]) span[j] = s;
    else span[j] = Span{std::min(span[j]->start_s, s.start_s), std::max(span[j]->end_s, s.end_s)};
  };
  std::optional<std::size_t> last_target;
  std::optional<Span> pending;  // deleted source time seen before any target phoneme
  for (const Step& step : path) {
    const Span src = step.move == Move::Insert ? Span{} : Span{source[step.source].start_s, source[step.source].end_s};
    switch (step.move) {
      case Move::Diagonal:
        extend(step.target, src);
        last_target = step.target;
        break;
      case Move::Insert:
        last_target = step.target;
        break;
      case Move::Delete:
        if (last_target) extend(*last_target, src);
        else pending = pending ? Span{pending->start_s, src.end_s} : src;
        break;
    }
    if (pending && last_target) {
      extend(*last_target, *pending);
      pending.reset();
    }
  }

  // Step 2b: phonemes without time (insertions, zero-length) join the block of the previous
  // timed phoneme (or of the first one); each block's interval is split by weight.
  std::vector<std::vector<std::size_t>> blocks;
  std::vector<std::size_t> leading;  // untimed phonemes before the first timed one
  for (std::size_t j = 0; j < target.size(); ++j) {
    const bool timed = span[j] && span[j]->end_s > span[j]->start_s;
    if (timed) {
      blocks.push_back(leading);
      leading.clear();
      blocks.back().push_back(j);
    } else if (blocks.empty()) {
      leading.push_back(j);
    } else {
      blocks.back().push_back(j);
    }
  }
  std::vector<TimedPhoneme> out;
  if (blocks.empty()) {  // espeak's span has zero length: nothing to distribute
    for (Phoneme p : target) out.push_back({p, source.front().start_s, source.front().start_s});
    return out;
  }
  for (const auto& block : blocks) {
    double start = 0.0, end = 0.0;
    bool first = true;
    std::vector<Phoneme> phonemes;
    for (std::size_t j : block) {
      phonemes.push_back(target[j]);
      if (!span[j]) continue;
      start = first ? span[j]->start_s : std::min(start, span[j]->start_s);
      end = first ? span[j]->end_s : std::max(end, span[j]->end_s);
      first = false;
    }
    if (block.size() == 1) {
      out.push_back({phonemes[0], start, end});
    } else {
      const auto pieces = split_interval(start, end, phonemes);
      out.insert(out.end(), pieces.begin(), pieces.end());
    }
  }
  // Snap to exact contiguity and to espeak's overall span.
  out.front().start_s = source.front().start_s;
  for (std::size_t k = 1; k < out.size(); ++k) out[k].start_s = out[k - 1].end_s;
  out.back().end_s = source.back().end_s;
  return out;
}

}  // namespace vl
