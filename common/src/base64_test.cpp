#include "visemelab/common/base64.hpp"

#include <gtest/gtest.h>

namespace vl {

TEST(Base64, Rfc4648Vectors) {
  EXPECT_EQ(base64_encode(""), "");
  EXPECT_EQ(base64_encode("f"), "Zg==");
  EXPECT_EQ(base64_encode("fo"), "Zm8=");
  EXPECT_EQ(base64_encode("foo"), "Zm9v");
  EXPECT_EQ(base64_encode("foob"), "Zm9vYg==");
  EXPECT_EQ(base64_encode("fooba"), "Zm9vYmE=");
  EXPECT_EQ(base64_encode("foobar"), "Zm9vYmFy");
  EXPECT_EQ(base64_encode(std::string("\x00\xff\xfe", 3)), "AP/+");
}

TEST(Base64, LargeInputHasNoPaddingOrBreaksInside) {
  // Longer than one internal chunk (3 MiB): the text must be one unbroken run.
  const std::size_t groups = (3u << 20) / 3 + 5;
  const std::string text = base64_encode(std::string(groups * 3 + 1, 'a'));
  ASSERT_EQ(text.size(), groups * 4 + 4);
  for (std::size_t g = 0; g < groups; ++g) ASSERT_EQ(text.compare(g * 4, 4, "YWFh"), 0) << "group " << g;
  EXPECT_EQ(text.substr(groups * 4), "YQ==");
}

}  // namespace vl
