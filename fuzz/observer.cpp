// Fuzz target: observer models (docs/formats.md, "Observer model") through ObserverModel::load
// against the bundled Walden (1977) map, as `visemelab simulate --observer` reads them; every
// row of a loaded model must be a distribution.
#include <cmath>

#include "fuzz_support.hpp"
#include "visemelab/common/paths.hpp"
#include "visemelab/experiment/observer.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const vl::VisemeMap map = vl::VisemeMap::load(vl::data_path("wordlists/visemes/walden1977.json"));
  const auto path = vl::fuzz::Scratch::get().write("observer.json", vl::fuzz::bytes(data, size));
  vl::fuzz::parse_or_input_error([&] {
    const vl::ObserverModel obs = vl::ObserverModel::load(path, map);
    for (const std::string& talker : obs.talkers())
      for (std::size_t s = 0; s < obs.class_count(); ++s) {
        double sum = 0.0;
        for (double p : obs.row(talker, s)) sum += p;
        if (!(std::fabs(sum - 1.0) < 1e-6)) __builtin_trap();
      }
  });
  return 0;
}
