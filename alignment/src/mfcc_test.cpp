#include "visemelab/alignment/mfcc.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "test_wav.hpp"
#include "visemelab/common/error.hpp"
#include "visemelab/test/error_of.hpp"

namespace vl::align {
namespace {

double frame_distance(const Features& a, std::size_t i, const Features& b, std::size_t j) {
  double sum = 0.0;
  for (std::size_t k = 0; k < a.dims; ++k) sum += std::pow(a.frame(i)[k] - b.frame(j)[k], 2);
  return std::sqrt(sum);
}

TEST(Mfcc, FramesEveryHopCentredOnTheirTime) {
  const MfccExtractor mfcc(16000);
  const Features f = mfcc.compute(std::vector<float>(16000, 0.0f));  // 1 s
  EXPECT_EQ(f.frames(), 101u);                                        // 0, 0.01, ..., 1.00 s
  EXPECT_DOUBLE_EQ(f.hop_s, 0.01);
  EXPECT_EQ(f.dims, 26u);  // c1..c12 and energy, and their deltas
}

TEST(Mfcc, SilenceIsFlatAndSoundIsLoudest) {
  const int rate = 22050;
  std::vector<float> x(rate / 2, 0.0f);
  const std::vector<float> t = test::tone(1000, 0.25, rate);
  x.insert(x.end(), t.begin(), t.end());
  x.resize(x.size() + rate / 2, 0.0f);
  const Features f = MfccExtractor(rate).compute(x);
  EXPECT_NEAR(f.energy_db[10], -50.0f, 1e-3f);  // floored 50 dB below the loudest
  EXPECT_NEAR(f.energy_db[62], 0.0f, 0.5f);     // in the tone
  EXPECT_NEAR(frame_distance(f, 5, f, 15), 0.0, 1e-5);
  EXPECT_GT(frame_distance(f, 5, f, 62), 1.0);
}

TEST(Mfcc, SameSoundAtTwoRatesLooksAlike) {
  // A 16 kHz and a 22.05 kHz recording of the same tones: features of the same tone are closer
  // than features of different tones (the filters stop below 8 kHz at both rates).
  auto features = [](int rate) {
    std::vector<float> x = test::tone(500, 0.3, rate);
    const std::vector<float> high = test::tone(3000, 0.3, rate);
    x.insert(x.end(), high.begin(), high.end());
    return MfccExtractor(rate).compute(x);
  };
  const Features a = features(16000), b = features(22050);
  EXPECT_LT(frame_distance(a, 15, b, 15), 0.5 * frame_distance(a, 15, b, 45));
  EXPECT_LT(frame_distance(a, 45, b, 45), 0.5 * frame_distance(a, 45, b, 15));
}

TEST(Mfcc, OptionsNameTheirField) {
  MfccOptions o;
  o.high_hz = 9000;
  EXPECT_EQ(vl::test::option_error([&] { MfccExtractor bad(16000, o); }),
            "high_hz: is above half the sample rate (16000 Hz)");
  o = MfccOptions{};
  o.cepstra = 40;
  EXPECT_THROW(o.validate(16000), OptionError);
}

}  // namespace
}  // namespace vl::align
