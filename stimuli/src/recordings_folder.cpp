#include "visemelab/stimuli/recordings_folder.hpp"

#include <algorithm>
#include <cctype>

#include "visemelab/common/error.hpp"

namespace vl {

const std::vector<std::string>& video_extensions() {
  static const std::vector<std::string> ext = {".mp4", ".mov", ".m4v", ".mkv", ".avi", ".webm", ".mpg", ".mpeg"};
  return ext;
}

std::filesystem::path find_recording(const std::filesystem::path& folder, const std::string& word) {
  std::vector<std::filesystem::path> found;
  for (const auto& ext : video_extensions())
    for (const auto& variant : {ext, [&] {
           std::string up = ext;
           for (char& c : up) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
           return up;
         }()}) {
      auto p = folder / (word + variant);
      if (std::filesystem::is_regular_file(p) &&
          std::find(found.begin(), found.end(), p) == found.end())
        found.push_back(p);
    }
  if (found.size() > 1)
    throw InputError(folder.string(), "word '" + word + "' has several recordings (" + found[0].filename().string() +
                                          ", " + found[1].filename().string() + "); keep one");
  return found.empty() ? std::filesystem::path() : found.front();
}

}  // namespace vl
