#include "visemelab/alignment/mfcc.hpp"

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <numbers>

#include "visemelab/common/error.hpp"

namespace vl::align {
namespace {

double hz_to_mel(double hz) { return 2595.0 * std::log10(1.0 + hz / 700.0); }
double mel_to_hz(double mel) { return 700.0 * (std::pow(10.0, mel / 2595.0) - 1.0); }

// FFTW's planner is not thread-safe (FFTW manual, "Thread safety"); executing a plan is.
std::mutex& planner_mutex() {
  static std::mutex m;
  return m;
}

}  // namespace

void MfccOptions::validate(int sample_rate_hz) const {
  if (!(frame_s > 0.005 && frame_s <= 0.1)) throw OptionError("frame_s", "must be in (0.005, 0.1] s");
  if (!(hop_s > 0.001 && hop_s <= frame_s)) throw OptionError("hop_s", "must be in (0.001 s, frame_s]");
  if (mel_bands < 4 || mel_bands > 128) throw OptionError("mel_bands", "must be 4 to 128");
  if (cepstra < 1 || cepstra >= mel_bands) throw OptionError("cepstra", "must be 1 to mel_bands - 1");
  if (!(low_hz >= 0 && high_hz > low_hz)) throw OptionError("high_hz", "must exceed low_hz >= 0");
  if (high_hz > 0.5 * sample_rate_hz)
    throw OptionError("high_hz", "is above half the sample rate (" + std::to_string(sample_rate_hz) + " Hz)");
  if (!(floor_db > 0)) throw OptionError("floor_db", "must be > 0");
  if (!(energy_weight >= 0)) throw OptionError("energy_weight", "must be >= 0");
}

// Buffers from fftw_alloc_* (SIMD-aligned as the plan expects), so that one plan serves every
// call, each with its own buffers (fftw_execute_dft_r2c, the "new-array execute" interface).
struct FftBuffers {
  double* in;
  fftw_complex* out;
  explicit FftBuffers(std::size_t n) : in(fftw_alloc_real(n)), out(fftw_alloc_complex(n / 2 + 1)) {}
  ~FftBuffers() {
    fftw_free(in);
    fftw_free(out);
  }
  FftBuffers(const FftBuffers&) = delete;
  FftBuffers& operator=(const FftBuffers&) = delete;
};

struct MfccExtractor::Fft {
  fftw_plan plan = nullptr;
  explicit Fft(std::size_t n) {
    FftBuffers b(n);
    std::lock_guard lock(planner_mutex());
    plan = fftw_plan_dft_r2c_1d(static_cast<int>(n), b.in, b.out, FFTW_ESTIMATE);
  }
  ~Fft() {
    std::lock_guard lock(planner_mutex());
    fftw_destroy_plan(plan);
  }
  Fft(const Fft&) = delete;
  Fft& operator=(const Fft&) = delete;
};

MfccExtractor::MfccExtractor(int sample_rate_hz, MfccOptions options)
    : sample_rate_hz_(sample_rate_hz), options_(options) {
  if (sample_rate_hz < 8000) throw OptionError("sample_rate_hz", "must be at least 8000");
  options_.validate(sample_rate_hz);
  window_ = static_cast<std::size_t>(std::lround(options_.frame_s * sample_rate_hz));
  hop_ = static_cast<std::size_t>(std::lround(options_.hop_s * sample_rate_hz));
  fft_size_ = 1;
  while (fft_size_ < window_) fft_size_ *= 2;
  hamming_.resize(window_);
  for (std::size_t n = 0; n < window_; ++n)
    hamming_[n] = 0.54 - 0.46 * std::cos(2.0 * std::numbers::pi * static_cast<double>(n) / static_cast<double>(window_ - 1));
  // Triangular filters with peaks equally spaced in mel (HTK Book, section 5.4).
  const double lo = hz_to_mel(options_.low_hz), hi = hz_to_mel(options_.high_hz);
  const int bands = options_.mel_bands;
  std::vector<double> edge_hz(static_cast<std::size_t>(bands) + 2);
  for (int i = 0; i < bands + 2; ++i) edge_hz[static_cast<std::size_t>(i)] = mel_to_hz(lo + (hi - lo) * i / (bands + 1));
  filters_.resize(static_cast<std::size_t>(bands));
  const double bin_hz = static_cast<double>(sample_rate_hz) / static_cast<double>(fft_size_);
  for (int b = 0; b < bands; ++b) {
    const double left = edge_hz[static_cast<std::size_t>(b)], centre = edge_hz[static_cast<std::size_t>(b) + 1],
                 right = edge_hz[static_cast<std::size_t>(b) + 2];
    for (std::size_t k = 0; k <= fft_size_ / 2; ++k) {
      const double f = static_cast<double>(k) * bin_hz;
      double w = 0.0;
      if (f > left && f <= centre) w = (f - left) / (centre - left);
      else if (f > centre && f < right) w = (right - f) / (right - centre);
      if (w > 0) filters_[static_cast<std::size_t>(b)].emplace_back(k, w);
    }
  }
  fft_ = std::make_unique<Fft>(fft_size_);
}

MfccExtractor::~MfccExtractor() = default;

Features MfccExtractor::compute(const std::vector<float>& samples) const {
  const std::size_t n = samples.size();
  const std::size_t frames = n / hop_ + 1;
  const std::size_t bands = static_cast<std::size_t>(options_.mel_bands);
  std::vector<double> log_mel(frames * bands);
  std::vector<double> energy(frames);
  const std::ptrdiff_t half = static_cast<std::ptrdiff_t>(window_ / 2);
  FftBuffers buf(fft_size_);
  for (std::size_t k = 0; k < frames; ++k) {
    const std::ptrdiff_t start = static_cast<std::ptrdiff_t>(k * hop_) - half;
    double e = 0.0;
    for (std::size_t i = 0; i < fft_size_; ++i) buf.in[i] = 0.0;
    for (std::size_t i = 0; i < window_; ++i) {
      const std::ptrdiff_t at = start + static_cast<std::ptrdiff_t>(i);
      if (at < 0 || at >= static_cast<std::ptrdiff_t>(n)) continue;
      const double x = samples[static_cast<std::size_t>(at)];
      const double prev = at > 0 ? samples[static_cast<std::size_t>(at - 1)] : 0.0;
      const double y = (x - 0.97 * prev) * hamming_[i];
      buf.in[i] = y;
      e += y * y;
    }
    fftw_execute_dft_r2c(fft_->plan, buf.in, buf.out);
    for (std::size_t b = 0; b < bands; ++b) {
      double sum = 0.0;
      for (const auto& [bin, w] : filters_[b]) {
        const double re = buf.out[bin][0], im = buf.out[bin][1];
        sum += w * (re * re + im * im);
      }
      log_mel[k * bands + b] = 10.0 * std::log10(sum + 1e-30);
    }
    energy[k] = 10.0 * std::log10(e + 1e-30);
  }
  // Floors relative to the utterance's maximum: silence of any kind becomes the same floor.
  const double max_band = *std::max_element(log_mel.begin(), log_mel.end());
  const double max_energy = *std::max_element(energy.begin(), energy.end());
  for (double& v : log_mel) v = std::max(v, max_band - options_.floor_db);
  for (double& v : energy) v = std::max(v, max_energy - options_.floor_db) - max_energy;

  const std::size_t ceps = static_cast<std::size_t>(options_.cepstra);
  Features f;
  f.dims = ceps + 1;
  f.hop_s = static_cast<double>(hop_) / sample_rate_hz_;
  f.values.resize(frames * f.dims);
  f.energy_db.resize(frames);
  // DCT-II of the log mel energies (in dB/10 so that cepstra and energy share a scale).
  std::vector<double> mean(ceps, 0.0);
  for (std::size_t k = 0; k < frames; ++k) {
    for (std::size_t c = 1; c <= ceps; ++c) {
      double sum = 0.0;
      for (std::size_t b = 0; b < bands; ++b)
        sum += log_mel[k * bands + b] / 10.0 *
               std::cos(std::numbers::pi * static_cast<double>(c) * (static_cast<double>(b) + 0.5) / static_cast<double>(bands));
      const double v = sum * std::sqrt(2.0 / static_cast<double>(bands));
      f.values[k * f.dims + c - 1] = static_cast<float>(v);
      mean[c - 1] += v;
    }
    f.energy_db[k] = static_cast<float>(energy[k]);
    f.values[k * f.dims + ceps] = static_cast<float>(options_.energy_weight * energy[k] / 10.0);
  }
  for (std::size_t c = 0; c < ceps; ++c) {
    const float m = static_cast<float>(mean[c] / static_cast<double>(frames));
    for (std::size_t k = 0; k < frames; ++k) f.values[k * f.dims + c] -= m;
  }
  if (options_.delta_weight <= 0) return f;
  // Deltas by linear regression over +-2 frames (HTK Book, eq. 5.16), edges repeated.
  Features out;
  out.hop_s = f.hop_s;
  out.energy_db = f.energy_db;
  out.dims = 2 * f.dims;
  out.values.resize(frames * out.dims);
  const auto at = [&](std::ptrdiff_t k, std::size_t c) {
    const std::size_t kk = static_cast<std::size_t>(std::clamp<std::ptrdiff_t>(k, 0, static_cast<std::ptrdiff_t>(frames) - 1));
    return f.values[kk * f.dims + c];
  };
  for (std::size_t k = 0; k < frames; ++k) {
    const std::ptrdiff_t kk = static_cast<std::ptrdiff_t>(k);
    for (std::size_t c = 0; c < f.dims; ++c) {
      out.values[k * out.dims + c] = f.values[k * f.dims + c];
      const float d = (at(kk + 1, c) - at(kk - 1, c)) + 2.0f * (at(kk + 2, c) - at(kk - 2, c));
      out.values[k * out.dims + f.dims + c] = static_cast<float>(options_.delta_weight) * d / 10.0f;
    }
  }
  return out;
}

}  // namespace vl::align
