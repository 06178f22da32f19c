#include "visemelab/analysis/information_transfer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace vl {

InformationTransfer information_transfer(const ConfusionMatrix& m) {
  InformationTransfer it;
  const double n = m.total();
  if (n <= 0) {
    it.relative = std::numeric_limits<double>::quiet_NaN();
    return it;
  }
  std::vector<double> col_total(m.columns(), 0.0);
  for (std::size_t i = 0; i < m.rows(); ++i)
    for (std::size_t j = 0; j < m.columns(); ++j) col_total[j] += m.count(i, j);
  for (std::size_t i = 0; i < m.rows(); ++i) {
    const double pi = m.row_total(i) / n;
    if (pi <= 0) continue;
    it.stimulus_entropy_bits -= pi * std::log2(pi);
    for (std::size_t j = 0; j < m.columns(); ++j) {
      const double pij = m.count(i, j) / n;
      if (pij > 0) it.transmitted_bits += pij * std::log2(pij / (pi * (col_total[j] / n)));
    }
  }
  it.relative = it.stimulus_entropy_bits > 0 ? it.transmitted_bits / it.stimulus_entropy_bits
                                             : std::numeric_limits<double>::quiet_NaN();
  return it;
}

const std::vector<Feature>& all_features() {
  static const std::vector<Feature> f{Feature::Place, Feature::Voicing, Feature::Manner, Feature::Nasality,
                                      Feature::Rounding};
  return f;
}

std::string_view feature_name(Feature f) {
  switch (f) {
    case Feature::Place: return "place";
    case Feature::Voicing: return "voicing";
    case Feature::Manner: return "manner";
    case Feature::Nasality: return "nasality";
    case Feature::Rounding: return "rounding";
  }
  return "?";
}

namespace {

std::string_view place(Phoneme p) {
  using P = Phoneme;
  switch (p) {
    case P::P: case P::B: case P::M: case P::W: return "bilabial";
    case P::F: case P::V: return "labiodental";
    case P::TH: case P::DH: return "dental";
    case P::T: case P::D: case P::S: case P::Z: case P::N: case P::L: return "alveolar";
    case P::SH: case P::ZH: case P::CH: case P::JH: case P::R: return "postalveolar";
    case P::Y: return "palatal";
    case P::K: case P::G: case P::NG: return "velar";
    case P::HH: return "glottal";
    default: return "";
  }
}

std::string_view manner(Phoneme p) {
  using P = Phoneme;
  switch (p) {
    case P::P: case P::B: case P::T: case P::D: case P::K: case P::G: return "stop";
    case P::F: case P::V: case P::TH: case P::DH: case P::S: case P::Z: case P::SH: case P::ZH: case P::HH:
      return "fricative";
    case P::CH: case P::JH: return "affricate";
    case P::M: case P::N: case P::NG: return "nasal";
    case P::L: case P::R: case P::W: case P::Y: return "approximant";
    default: return "";
  }
}

bool voiceless(Phoneme p) {
  using P = Phoneme;
  return p == P::P || p == P::T || p == P::K || p == P::F || p == P::TH || p == P::S || p == P::SH ||
         p == P::CH || p == P::HH;
}

bool rounded(Phoneme p) {
  using P = Phoneme;
  return p == P::W || p == P::R || p == P::SH || p == P::ZH || p == P::CH || p == P::JH;
}

}  // namespace

std::string_view feature_value(Feature f, Phoneme c) {
  if (!is_consonant(c)) throw std::invalid_argument("feature_value: not a consonant");
  switch (f) {
    case Feature::Place: return place(c);
    case Feature::Voicing: return voiceless(c) ? "voiceless" : "voiced";
    case Feature::Manner: return manner(c);
    case Feature::Nasality: return manner(c) == "nasal" ? "nasal" : "oral";
    case Feature::Rounding: return rounded(c) ? "rounded" : "unrounded";
  }
  return "";
}

ConfusionMatrix feature_confusion(const ConfusionMatrix& phonemes, Feature f) {
  const auto& cons = consonants();
  if (phonemes.rows() != cons.size() || phonemes.columns() != cons.size() + 1)
    throw std::invalid_argument("feature_confusion: expects a phoneme_confusion() matrix");
  std::vector<std::string> values;
  std::vector<std::size_t> group(cons.size());
  for (std::size_t i = 0; i < cons.size(); ++i) {
    const std::string v(feature_value(f, cons[i]));
    auto it = std::find(values.begin(), values.end(), v);
    if (it == values.end()) it = values.insert(values.end(), v);
    group[i] = static_cast<std::size_t>(it - values.begin());
  }
  ConfusionMatrix m(values, values);
  for (std::size_t i = 0; i < cons.size(); ++i)
    for (std::size_t j = 0; j < phonemes.columns(); ++j) {
      const double n = phonemes.count(i, j);
      if (n == 0) continue;
      m.add(group[i], j == phonemes.none_column() ? std::nullopt : std::optional<std::size_t>(group[j]), n);
    }
  return m;
}

}  // namespace vl
