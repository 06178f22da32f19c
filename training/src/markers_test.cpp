// MARKERS.csv and POINTS.json readers: bad input ends in InputError naming the file.
#include "visemelab/training/markers.hpp"

#include <gtest/gtest.h>

#include <string>

#include "visemelab/common/error.hpp"

namespace vl::training {
namespace {

// A number beyond double's range makes nlohmann's parser throw out_of_range, not parse_error;
// it escaped parse_marker_points uncaught (found by fuzz/marker_points.cpp; the input is
// committed in fuzz/corpus/marker_points/).
TEST(MarkerPoints, NumberBeyondDoubleIsAnInputError) {
  try {
    parse_marker_points("{\"format\": \"visemelab.marker-points.v1\", \"markers\": {\"a\": {\"vertex\": 6" +
                            std::string(400, '6') + "}}}",
                        "points.json");
    FAIL() << "parsed";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("points.json: not valid JSON"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace vl::training
