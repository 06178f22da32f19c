#include "command_registry.hpp"

#include <regex>
#include <sstream>

#include "visemelab/common/error.hpp"

namespace vl::cli {

std::vector<Command>& commands() {
  static std::vector<Command> all;
  return all;
}

Registration::Registration(std::string name, std::string description, Setup setup) {
  commands().push_back(Command{std::move(name), std::move(description), std::move(setup)});
}

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

FrameSize parse_frame_size(const std::string& text, const std::string& option) {
  static const std::regex pattern(R"((\d{1,5})x(\d{1,5}))");
  std::smatch m;
  if (!std::regex_match(text, m, pattern))
    throw InputError(option, "expected WIDTHxHEIGHT, e.g. 640x480, got '" + text + "'");
  FrameSize size{std::stoi(m[1]), std::stoi(m[2])};
  auto ok = [](int v) { return v >= 16 && v <= 4096 && v % 2 == 0; };
  if (!ok(size.width_px) || !ok(size.height_px))
    throw InputError(option, "width and height must be even and between 16 and 4096 (H.264 4:2:0), got '" + text + "'");
  return size;
}

}  // namespace vl::cli
