// Fuzz target: an experiment plan folder (docs/formats.md, "Plan") through Plan::load.
//
// Input: plan.json, a line "=====", then the participant CSV written as P01.csv. plan.json
// records each CSV's SHA-256, which a mutation cannot keep right; so that the CSV reader is
// reached at all, the text @SHA256@ in plan.json is replaced by the CSV's real hash first
// (the committed seeds use it).
#include "fuzz_support.hpp"
#include "visemelab/common/sha256.hpp"
#include "visemelab/experiment/plan.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto parts = vl::fuzz::split_parts(vl::fuzz::bytes(data, size), 2);
  std::string json(parts[0]);
  const std::string hash = vl::sha256_hex(parts[1]);
  for (std::size_t at = json.find("@SHA256@"); at != std::string::npos; at = json.find("@SHA256@", at))
    json.replace(at, 8, hash);
  const auto& scratch = vl::fuzz::Scratch::get();
  scratch.write("plan.json", json);
  scratch.write("P01.csv", parts[1]);
  vl::fuzz::parse_or_input_error([&] {
    const vl::Plan plan = vl::Plan::load(scratch.dir());
    for (const std::string& p : plan.participants())
      for (int s = 1; s <= plan.sessions(); ++s) vl::fuzz::parse_or_input_error([&] { plan.session_trials(p, s); });
  });
  return 0;
}
