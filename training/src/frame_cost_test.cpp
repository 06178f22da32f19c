// The stage-2 residual: value equals the synthesis engine's Cohen–Massaro value, and the
// per-term Jacobian equals pure automatic differentiation and finite differences.
#include "visemelab/training/frame_cost.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "visemelab/synthesis/coarticulation.hpp"

namespace vl::training {
namespace {

struct Fixture {
  Segments segs{{Phoneme::SIL, 0.0, 0.15}, {Phoneme::S, 0.15, 0.27}, {Phoneme::T, 0.27, 0.33},
                {Phoneme::UW, 0.33, 0.55}, {Phoneme::S, 0.55, 0.62}, {Phoneme::SIL, 0.62, 0.8}};
  // Slots: sil, s, t, uw with distinct, asymmetric definitions and c != 1.
  std::vector<Definition> defs{{0.5, 1.0, 12, 12, 1.0, 0.0}, {1.0, 0.3, 9, 14, 1.3, 0.01},
                               {2.0, 0.5, 15, 10, 0.8, -0.02}, {9.0, 4.0, 8, 10, 1.1, 0.03}};
  std::vector<int> slot_of{0, 1, 2, 3, 1, 0};
  std::vector<SlotBlock> blocks;
  std::shared_ptr<UtteranceTerms> terms = std::make_shared<UtteranceTerms>();
  Fixture() {
    for (const auto& d : defs) blocks.push_back(to_block(d));
    for (std::size_t i = 0; i < segs.size(); ++i) terms->terms.push_back({slot_of[i], segs[i].centre_s()});
    terms->block_count = 4;
  }
  std::vector<const double*> pointers() const {
    std::vector<const double*> p;
    for (const auto& b : blocks) p.push_back(b.data());
    return p;
  }
};

TEST(TrainingFrameCost, ValueMatchesSynthesisEngine) {
  Fixture fx;
  std::vector<DominanceSource> sources;
  for (std::size_t i = 0; i < fx.segs.size(); ++i)
    sources.push_back({fx.defs[static_cast<std::size_t>(fx.slot_of[i])], fx.segs[i].centre_s()});
  const auto p = fx.pointers();
  for (double t = 0.0; t <= 0.8; t += 0.013) {
    EXPECT_NEAR(frame_value(*fx.terms, p.data(), t), cohen_massaro_value(sources, t), 1e-12) << t;
  }
}

TEST(TrainingFrameCost, PerTermJacobianEqualsFullAutoDiffAndFiniteDifferences) {
  Fixture fx;
  const auto p = fx.pointers();
  for (double t : {0.05, 0.2, 0.3, 0.41, 0.44, 0.58, 0.75}) {
    const FrameObservation obs{t, 3.0, 1.0 / 12.0};
    auto fast = make_frame_cost(fx.terms, obs);
    auto reference = make_reference_frame_cost(fx.terms, obs);
    double r_fast, r_ref;
    std::vector<std::vector<double>> j_fast(4, std::vector<double>(kBlockSize)), j_ref = j_fast;
    std::vector<double*> jf, jr;
    for (int j = 0; j < 4; ++j) {
      jf.push_back(j_fast[static_cast<std::size_t>(j)].data());
      jr.push_back(j_ref[static_cast<std::size_t>(j)].data());
    }
    ASSERT_TRUE(fast->Evaluate(p.data(), &r_fast, jf.data()));
    ASSERT_TRUE(reference->Evaluate(p.data(), &r_ref, jr.data()));
    EXPECT_NEAR(r_fast, r_ref, 1e-13);
    EXPECT_NEAR(r_fast, (frame_value(*fx.terms, p.data(), t) - 3.0) / 12.0, 1e-13);
    double max_abs = 0.0;
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < kBlockSize; ++i) {
        const double a = j_fast[static_cast<std::size_t>(j)][static_cast<std::size_t>(i)];
        EXPECT_NEAR(a, j_ref[static_cast<std::size_t>(j)][static_cast<std::size_t>(i)], 1e-12) << "t " << t << " block " << j << " field " << i;
        max_abs = std::max(max_abs, std::abs(a));
        // Central finite difference on the same field.
        auto blocks = fx.blocks;
        const double h = 1e-6;
        blocks[static_cast<std::size_t>(j)][static_cast<std::size_t>(i)] += h;
        std::vector<const double*> pp;
        for (const auto& b : blocks) pp.push_back(b.data());
        const double up = frame_value(*fx.terms, pp.data(), t);
        blocks[static_cast<std::size_t>(j)][static_cast<std::size_t>(i)] -= 2 * h;
        const double down = frame_value(*fx.terms, pp.data(), t);
        EXPECT_NEAR(a, (up - down) / (2 * h) / 12.0, 1e-6) << "t " << t << " block " << j << " field " << i;
      }
    EXPECT_GT(max_abs, 1e-3);  // the derivatives are not trivially zero
  }
}

TEST(TrainingFrameCost, BlockRoundTrip) {
  const Definition d{3.5, 0.3, 8.0, 14.0, 1.2, -0.01};
  const Definition e = from_block(to_block(d));
  EXPECT_NEAR(e.alpha, 0.3, 1e-15);
  EXPECT_NEAR(e.theta_carryover, 14.0, 1e-13);
  EXPECT_DOUBLE_EQ(e.target, 3.5);
  EXPECT_DOUBLE_EQ(e.peak_offset_s, -0.01);
}

}  // namespace
}  // namespace vl::training
