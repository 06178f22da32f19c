// Viseme classes from data: agglomerative clustering of a talker's consonant confusion matrix
// (in the spirit of Walden et al. 1977, whose criterion was 75% of responses within a class).
//
// Counts n_ij are consonant responses (the `none` column is left out: it says nothing about
// which class a stimulus was taken for); p(j|i) = n_ij / sum_j n_ij. Then
//   sim(i, j)  = (p(j|i) + p(i|j)) / 2                 (symmetric confusability)
//   link(A, B) = mean of sim(i, j) over i in A, j in B  (average linkage, UPGMA)
//   within(A)  = sum_{i,j in A} n_ij / sum_{i in A, all consonants j} n_ij
// Starting from one class per consonant, while some presented class is below the criterion
// (within < criterion), the most linked pair that includes at least one such class is merged
// (ties: the pair whose first members come first in phoneme order). Classes that already meet
// the criterion are therefore never merged with each other, and average linkage keeps a large
// class from absorbing everything merely because it offers more response alternatives. Consonants never presented stay singletons
// unless responses to presented consonants pull them in.
//
//   auto c = vl::cluster_visemes(vl::phoneme_confusion(scored, talker), 0.75);
//   vl::VisemeMap::from_classes("natural-data", "...", c.classes).save("visemes.json");
#pragma once
#include <vector>

#include "visemelab/analysis/confusion_matrix.hpp"
#include "visemelab/wordlists/viseme_map.hpp"

namespace vl {

struct ClusterMerge {
  std::vector<Phoneme> a, b;  ///< the two classes merged
  double link = 0;            ///< their link value when merged
};

struct Clustering {
  std::vector<VisemeClass> classes;  ///< in phoneme order of their first member; name "p b m"
  std::vector<double> within;        ///< within(A) per class; NaN for a class never presented
  std::vector<ClusterMerge> merges;  ///< in the order they were made
};

/// `phonemes` must be a phoneme_confusion() matrix; criterion in (0, 1].
Clustering cluster_visemes(const ConfusionMatrix& phonemes, double criterion = 0.75);

}  // namespace vl
