// Kabsch/Umeyama alignment recovers a known rotation, translation and scale.
#include "visemelab/training/rigid_alignment.hpp"

#include <gtest/gtest.h>

#include <random>

#include <Eigen/Geometry>

namespace vl::training {
namespace {

TEST(TrainingRigidAlignment, RecoversKnownSimilarity) {
  std::mt19937 rng(3);
  std::normal_distribution<double> g(0.0, 40.0);
  std::vector<Eigen::Vector3d> from, to;
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.3, -1.0, 0.4).normalized()).toRotationMatrix();
  const Eigen::Vector3d t(12.0, -40.0, 7.5);
  for (int i = 0; i < 8; ++i) {
    from.emplace_back(g(rng), g(rng), g(rng));
    to.push_back(1.08 * (R * from.back()) + t);
  }
  const auto S = fit_similarity(from, to, true);
  EXPECT_NEAR(S.scale, 1.08, 1e-12);
  EXPECT_LT((S.rotation - R).norm(), 1e-12);
  EXPECT_LT((S.translation - t).norm(), 1e-9);
  const auto K = fit_similarity(from, to, false);  // rigid only: scale stays 1
  EXPECT_DOUBLE_EQ(K.scale, 1.0);
  EXPECT_LT((K.rotation - R).norm(), 1e-9);
  // Composition.
  const auto C = S.then_after(K);
  EXPECT_LT((C.apply(from[0]) - S.apply(K.apply(from[0]))).norm(), 1e-9);
}

TEST(TrainingRigidAlignment, RejectsCollinearPoints) {
  std::vector<Eigen::Vector3d> a{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  EXPECT_THROW(fit_similarity(a, a, false), std::invalid_argument);
}

}  // namespace
}  // namespace vl::training
