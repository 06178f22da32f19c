// Transmitted information (Miller & Nicely 1955) of a confusion matrix, for viseme classes and
// for phonetic features of the initial consonant.
//
//   T(x;y) = sum_ij p_ij log2(p_ij / (p_i p_j)),  p_ij = n_ij / N  (bits)
//   H(x)   = -sum_i p_i log2 p_i                                (stimulus entropy, bits)
//   relative = T / H(x)
// Every column counts as a response category, `none` included (a `none` response carries no
// information about the stimulus, so it lowers T). Feature matrices are built by pooling the
// consonant-level matrix's rows and columns by feature value (`none` stays its own column).
//
//   auto it = vl::information_transfer(vl::phoneme_confusion(scored, talker));
//   auto voicing = vl::information_transfer(vl::feature_confusion(m, vl::Feature::Voicing));
#pragma once
#include <string>
#include <string_view>
#include <vector>

#include "visemelab/analysis/confusion_matrix.hpp"

namespace vl {

struct InformationTransfer {
  double transmitted_bits = 0;
  double stimulus_entropy_bits = 0;
  double relative = 0;  ///< T / H(x); NaN when H(x) = 0
};

InformationTransfer information_transfer(const ConfusionMatrix& m);

enum class Feature { Place, Voicing, Manner, Nasality, Rounding };
const std::vector<Feature>& all_features();
std::string_view feature_name(Feature f);  ///< "place", "voicing", "manner", "nasality", "rounding"

/// Value of a consonant's feature, e.g. place of /f/ = "labiodental". Classification in
/// information_transfer.cpp (standard English phonetics; /w/ counted bilabial, /r/ postalveolar;
/// rounding: /w r sh zh ch jh/ are produced with lip rounding in English).
std::string_view feature_value(Feature f, Phoneme consonant);

/// Pools a phoneme_confusion() matrix by feature value.
ConfusionMatrix feature_confusion(const ConfusionMatrix& phonemes, Feature f);

}  // namespace vl
