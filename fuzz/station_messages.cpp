// Fuzz target: the stations protocol's messages (docs/formats.md §12), read from the network by
// the coordinator and by every station. Whatever decodes must encode and decode again to the
// same message.
#include "fuzz_support.hpp"
#include "visemelab/stations/messages.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = vl::fuzz::bytes(data, size);
  vl::fuzz::parse_or_input_error([&] {
    const vl::stations::StationMessage m = vl::stations::decode_station_message(text);
    const std::string again = vl::stations::encode(m);
    if (vl::stations::encode(vl::stations::decode_station_message(again)) != again) __builtin_trap();
  });
  vl::fuzz::parse_or_input_error([&] {
    const vl::stations::CoordinatorMessage m = vl::stations::decode_coordinator_message(text);
    const std::string again = vl::stations::encode(m);
    if (vl::stations::encode(vl::stations::decode_coordinator_message(again)) != again) __builtin_trap();
  });
  return 0;
}
