// Mel-frequency cepstral coefficients (MFCCs): the spectral features the aligner compares.
//
// The usual recipe (Davis & Mermelstein 1980; the HTK Book's MFCC chapter for the details):
// pre-emphasis y[n] = x[n] - 0.97 x[n-1]; 25 ms Hamming windows every 10 ms, each centred on
// its frame time k x hop (zero outside the signal); power spectrum by FFTW; 26 triangular
// filters equally spaced on the mel scale m = 2595 log10(1 + f / 700) between 100 and 7600 Hz
// (below 8 kHz, so a 16 kHz and a 22.05 kHz recording give comparable features); log filter
// energies floored 50 dB below the utterance's strongest (digital silence and room noise look
// alike); DCT-II. The features of frame k are c1..c12, mean-normalised over the utterance
// (cepstral mean normalisation removes the talker's and channel's average spectral tilt),
// followed by the frame's log energy relative to the utterance's loudest frame (energy_weight),
// then the deltas of all 13 (delta_weight; linear regression over +-2 frames), 26 numbers a
// frame. The weights were chosen on the Festival accuracy test (docs/formats.md §3).
//
//   vl::align::MfccExtractor mfcc(22050);
//   vl::align::Features f = mfcc.compute(samples);    // f.frames() rows of f.dims() numbers
// compute() may be called from several threads at once.
#pragma once
#include <cstddef>
#include <memory>
#include <vector>

namespace vl::align {

struct MfccOptions {
  double frame_s = 0.025;       ///< analysis window length
  double hop_s = 0.010;         ///< frame step
  int mel_bands = 26;
  int cepstra = 12;             ///< c1..c12 (c0 is replaced by the relative energy below)
  double low_hz = 100.0;
  double high_hz = 7600.0;
  double floor_db = 50.0;       ///< log energies floored this far below the utterance's maximum
  double energy_weight = 1.5;   ///< weight of the relative log energy (in units of 10 dB)
  double delta_weight = 2.0;    ///< weight of the deltas (0: none)
  /// Throws OptionError naming the field unless every value is usable at sample_rate_hz.
  void validate(int sample_rate_hz) const;
};

/// Feature frames, frame k centred at k x hop_s seconds.
struct Features {
  std::size_t dims = 0;
  std::vector<float> values;      ///< frames() x dims, row-major
  std::vector<float> energy_db;   ///< per frame: log energy relative to the loudest frame (<= 0)
  double hop_s = 0.0;
  std::size_t frames() const { return dims ? values.size() / dims : 0; }
  const float* frame(std::size_t k) const { return values.data() + k * dims; }
};

class MfccExtractor {
 public:
  explicit MfccExtractor(int sample_rate_hz, MfccOptions options = {});
  ~MfccExtractor();
  MfccExtractor(const MfccExtractor&) = delete;
  MfccExtractor& operator=(const MfccExtractor&) = delete;

  Features compute(const std::vector<float>& samples) const;
  int sample_rate_hz() const { return sample_rate_hz_; }

 private:
  struct Fft;
  int sample_rate_hz_;
  MfccOptions options_;
  std::size_t window_ = 0, hop_ = 0, fft_size_ = 0;
  std::vector<double> hamming_;
  std::vector<std::vector<std::pair<std::size_t, double>>> filters_;  ///< per band: (bin, weight)
  std::unique_ptr<Fft> fft_;
};

}  // namespace vl::align
