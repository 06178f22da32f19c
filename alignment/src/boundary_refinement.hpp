// Boundary refinement (internal to vl_alignment): a boundary that the DTW path carries only
// roughly, placed again on the signal itself where phonetic labelling puts it. The aligner
// applies it to espeak-ng's reference and, after the path has carried the boundaries, to the
// recording (docs/formats.md §3, "Aligned recordings", gives the measured effect):
//   Segments refined = vl::align::sonorants_end_mid_glide(segments, mfcc_features);
#pragma once
#include <vector>

#include "visemelab/alignment/mfcc.hpp"
#include "visemelab/synthesis/segments.hpp"

namespace vl::align {

/// Between a liquid, glide or nasal and the vowel after it the formants glide from one to the
/// other, and phonetic labelling puts the boundary where the spectrum changes fastest (a
/// nasal's release, the middle of a liquid's glide). So each such consonant ends (and the vowel
/// starts) at the frame k of largest |static(k+1) - static(k-1)| (c1..c12 and energy of f)
/// from 40 ms after the consonant's start to its end as given (so it keeps at least 40 ms).
Segments sonorants_end_mid_glide(Segments segs, const Features& f);

}  // namespace vl::align
