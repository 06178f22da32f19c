#include "visemelab/alignment/testing/festival.hpp"

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "visemelab/common/error.hpp"

namespace vl::align::testing {

std::optional<Phoneme> festival_to_arpabet(const std::string& phone) {
  if (phone == "pau" || phone == "h#" || phone == "brth") return Phoneme::SIL;
  if (phone == "ax") return phoneme_from_arpabet("ah");
  if (phone == "axr") return phoneme_from_arpabet("er");
  return phoneme_from_arpabet(phone);
}

Segments read_festival_segs(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path.string(), "cannot open");
  std::string line;
  int n = 0;
  bool body = false;
  Segments segs;
  double start = 0.0;
  while (std::getline(in, line)) {
    ++n;
    if (!body) {
      body = line == "#";
      continue;
    }
    std::istringstream fields(line);
    double end = 0.0;
    int colour = 0;
    std::string phone;
    if (!(fields >> end >> colour >> phone)) throw InputError(SourceLocation{path.string(), n}, "not 'END 100 PHONE'");
    const auto ph = festival_to_arpabet(phone);
    if (!ph) throw InputError(SourceLocation{path.string(), n}, "unknown Festival phone '" + phone + "'");
    // Festival may give two pauses in a row; they are one silence.
    if (!segs.empty() && *ph == Phoneme::SIL && segs.back().phoneme == Phoneme::SIL)
      segs.back().end_s = end;
    else
      segs.push_back({*ph, start, end});
    start = end;
  }
  if (segs.empty()) throw InputError(path.string(), "no segments");
  return segs;
}

bool festival_available() {
  return std::system("command -v festival >/dev/null 2>&1") == 0 &&
         std::filesystem::exists("/usr/share/festival/voices/english/kal_diphone");
}

std::vector<FestivalWord> speak_with_festival(const std::vector<std::string>& words, double stretch,
                                              const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  const std::filesystem::path script = dir / "speak.scm";
  {
    std::ofstream s(script);
    s << "(voice_kal_diphone)\n(Parameter.set 'Duration_Stretch " << stretch << ")\n";
    for (const std::string& w : words) {
      const std::string base = (dir / w).string();
      s << "(set! utt (Utterance Text \"" << w << "\"))\n(utt.synth utt)\n(utt.save.wave utt \"" << base
        << ".wav\" 'riff)\n(utt.save.segs utt \"" << base << ".segs\")\n";
    }
  }
  const std::string command = "festival -b '" + script.string() + "' >'" + (dir / "festival.log").string() + "' 2>&1";
  if (std::system(command.c_str()) != 0) throw std::runtime_error("festival failed: " + command);
  std::vector<FestivalWord> out;
  for (const std::string& w : words) out.push_back({w, dir / (w + ".wav"), read_festival_segs(dir / (w + ".segs"))});
  return out;
}

}  // namespace vl::align::testing
