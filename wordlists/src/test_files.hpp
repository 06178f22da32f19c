// Internal test helper: writes small input files into GoogleTest's temporary directory.
#pragma once
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "visemelab/common/error.hpp"

namespace vl::wordlists_test {

inline std::filesystem::path write_temp(const std::string& name, const std::string& content) {
  const std::filesystem::path path = std::filesystem::path(::testing::TempDir()) / name;
  std::ofstream(path, std::ios::binary) << content;
  return path;
}

/// The InputError message of fn(), or "" if fn did not throw one.
template <typename Fn>
std::string input_error_of(Fn&& fn) {
  try {
    fn();
  } catch (const vl::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace vl::wordlists_test
