#include "visemelab/alignment/natural_recordings.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cctype>
#include <fstream>
#include <vector>

#include "visemelab/common/error.hpp"
#include "visemelab/stimuli/recordings_folder.hpp"

namespace vl::align {
namespace {

bool is_wav(const std::filesystem::path& p) {
  std::string ext = p.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".wav";
}

// Runs `ffmpeg` with these arguments (no shell, so any file name is safe); its stderr goes to
// `log`. The exit status, or -1 if it could not be started.
int run_ffmpeg(const std::vector<std::string>& args, const std::filesystem::path& log) {
  std::vector<char*> argv;
  std::vector<std::string> all{"ffmpeg"};
  all.insert(all.end(), args.begin(), args.end());
  for (std::string& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    if (FILE* f = std::fopen(log.c_str(), "w")) dup2(fileno(f), STDERR_FILENO);
    execvp("ffmpeg", argv.data());
    _exit(127);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

std::filesystem::path word_recording_file(const std::filesystem::path& folder, const std::string& word) {
  const std::filesystem::path wav = folder / (word + ".wav");
  if (std::filesystem::is_regular_file(wav)) return wav;
  return find_recording(folder, word);
}

Recording read_word_recording(const std::filesystem::path& file) {
  if (is_wav(file)) return read_recording(file);
  if (!std::filesystem::is_regular_file(file)) throw InputError(file.string(), "cannot open (missing or unreadable)");
  static std::atomic<int> counter{0};
  const std::string stem = "visemelab-align-" + std::to_string(getpid()) + "-" + std::to_string(counter++);
  const std::filesystem::path tmp = std::filesystem::temp_directory_path();
  const std::filesystem::path wav = tmp / (stem + ".wav"), log = tmp / (stem + ".log");
  const int rc = run_ffmpeg({"-nostdin", "-v", "error", "-y", "-i", file.string(), "-vn", "-ac", "1", "-c:a",
                             "pcm_s16le", "-f", "wav", wav.string()},
                            log);
  std::string message;
  {
    std::ifstream in(log);
    std::getline(in, message);
  }
  std::error_code ignored;
  std::filesystem::remove(log, ignored);
  if (rc != 0) {
    std::filesystem::remove(wav, ignored);
    if (rc == 127) throw InputError(file.string(), "a video, and the ffmpeg program (Debian ffmpeg) that extracts its sound is not installed");
    throw InputError(file.string(), "ffmpeg could not extract its sound" + (message.empty() ? "" : ": " + message));
  }
  Recording r = read_recording(wav);
  std::filesystem::remove(wav, ignored);
  r.source = file.string();
  return r;
}

}  // namespace vl::align
