// Fuzz target: a training corpus (docs/formats.md, "CORPUS.csv") through read_corpus with
// the bundled baseline parameter set, as `visemelab train --corpus` reads it.
//
// Input: CORPUS.csv, "=====", a segments CSV written as a.csv, "=====", a tracks CSV written
// as a.tracks.csv (the committed seeds' CORPUS.csv names those two files).
#include "fuzz_support.hpp"
#include "visemelab/training/corpus.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const vl::ParameterSet set = vl::ParameterSet::load(vl::ParameterSet::bundled_path("baseline"));
  const auto parts = vl::fuzz::split_parts(vl::fuzz::bytes(data, size), 3);
  const auto& scratch = vl::fuzz::Scratch::get();
  const auto corpus = scratch.write("CORPUS.csv", parts[0]);
  scratch.write("a.csv", parts[1]);
  scratch.write("a.tracks.csv", parts[2]);
  vl::fuzz::parse_or_input_error([&] { vl::training::read_corpus(corpus, set); });
  return 0;
}
