#include "visemelab/common/sha256.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "visemelab/common/error.hpp"

namespace vl {

TEST(Sha256, MatchesKnownVectors) {
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

TEST(Sha256, FileEqualsBytes) {
  auto p = std::filesystem::temp_directory_path() / "vl_sha_test.txt";
  { std::ofstream(p) << "abc"; }
  EXPECT_EQ(sha256_file(p), sha256_hex("abc"));
  std::filesystem::remove(p);
  EXPECT_THROW(sha256_file(p), InputError);
}

}  // namespace vl
