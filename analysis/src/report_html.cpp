#include "visemelab/analysis/report_html.hpp"

#include "visemelab/common/atomic_file.hpp"
#include "visemelab/common/base64.hpp"

namespace vl::html {

std::string escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string image(const std::filesystem::path& png, const std::string& alt) {
  return "<img alt=\"" + escape(alt) + "\" src=\"data:image/png;base64," + base64_encode(read_file(png)) + "\">";
}

void Table::row(const std::vector<std::string>& cells) { rows_.push_back(cells); }

std::string Table::str() const {
  std::string out = "<table>\n<tr>";
  for (const auto& h : header_) out += "<th>" + escape(h) + "</th>";
  out += "</tr>\n";
  for (const auto& r : rows_) {
    out += "<tr>";
    for (const auto& c : r) out += "<td>" + escape(c) + "</td>";
    out += "</tr>\n";
  }
  return out + "</table>\n";
}

std::string page(const std::string& title, const std::string& body) {
  return "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" + escape(title) +
         "</title>\n<style>\n"
         "body{font-family:'DejaVu Sans',Helvetica,Arial,sans-serif;max-width:1300px;margin:2em auto;color:#222}\n"
         "table{border-collapse:collapse;margin:0.5em 0 1.5em}\n"
         "th,td{border:1px solid #bbb;padding:3px 8px;text-align:left;font-size:0.9em}\n"
         "th{background:#eee} img{max-width:100%;border:1px solid #ddd}\n"
         ".warn{background:#fde2c8;border:2px solid #d55e00;padding:0.6em;font-weight:bold}\n"
         ".key{font-size:1.1em} code{font-size:0.85em}\n"
         "</style></head>\n<body>\n" +
         body + "\n</body></html>\n";
}

}  // namespace vl::html
