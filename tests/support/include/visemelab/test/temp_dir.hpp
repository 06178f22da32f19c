// A fresh, empty folder for one test, removed when the object goes out of scope. Names are
// unique per process and object, so tests run in parallel (ctest -j) never share one.
//   vl::test::TempDir dir("export");
//   auto csv = dir.write("trials.csv", "participant,...\n");
//   run(dir / "out");
#pragma once
#include <filesystem>
#include <string>

namespace vl::test {

class TempDir {
 public:
  explicit TempDir(const std::string& name = "test");
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }
  /// Writes `text` to path()/name (creating folders) and returns that path.
  std::filesystem::path write(const std::string& name, const std::string& text) const;

 private:
  std::filesystem::path path_;
};

}  // namespace vl::test
