// Building blocks of the self-contained HTML pages (report.html, comparison.html): escaping,
// tables, and PNGs embedded as base64 data URIs so that one file can be mailed to a PI.
//
//   vl::html::Table t({"talker", "p"});
//   t.row({"natural", "0.689"});
//   std::string page = vl::html::page("Viseme report", "<h1>...</h1>" + t.str() + vl::html::image("bubbles.png", "..."));
#pragma once
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace vl::html {

std::string escape(std::string_view text);
/// <img> with the PNG file's bytes inline (data:image/png;base64,..., vl::base64_encode).
std::string image(const std::filesystem::path& png, const std::string& alt);

class Table {
 public:
  explicit Table(std::vector<std::string> header) : header_(std::move(header)) {}
  /// Cells are escaped.
  void row(const std::vector<std::string>& cells);
  std::string str() const;
  bool empty() const { return rows_.empty(); }

 private:
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
};

/// A complete page with a small embedded style sheet.
std::string page(const std::string& title, const std::string& body);

}  // namespace vl::html
