#include "visemelab/common/atomic_file.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace vl {

TEST(AtomicFile, NothingLeftWhenNotCommitted) {
  auto dir = std::filesystem::temp_directory_path() / "vl_atomic_test";
  std::filesystem::remove_all(dir);
  auto target = dir / "out.csv";
  try {
    AtomicFile f(target);
    f.stream() << "half";
    throw std::runtime_error("boom");
  } catch (const std::runtime_error&) {
  }
  EXPECT_FALSE(std::filesystem::exists(target));
  EXPECT_TRUE(std::filesystem::is_empty(dir));
  write_file_atomically(target, "whole\n");
  EXPECT_EQ(read_file(target), "whole\n");
  std::filesystem::remove_all(dir);
}

}  // namespace vl
