// Fuzz target: the tidy trials CSV (docs/formats.md, "Trials CSV") through both of its readers:
// the experiment's read_trials_csv and the analysis's load_trials (with its pooling check).
#include "fuzz_support.hpp"
#include "visemelab/analysis/trials.hpp"
#include "visemelab/experiment/trials_csv.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = vl::fuzz::Scratch::get().write("trials.csv", vl::fuzz::bytes(data, size));
  vl::fuzz::parse_or_input_error([&] { vl::read_trials_csv(path); });
  vl::fuzz::parse_or_input_error([&] {
    const vl::TrialLog log = vl::load_trials({path});
    vl::check_poolable(log, false);
  });
  return 0;
}
