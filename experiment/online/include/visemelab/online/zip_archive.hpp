// Zip archives through libzip: what a JATOS study archive (.jzip) and a JATOS results archive
// are. Writing goes to a temporary file beside the target that is renamed onto it only when the
// whole archive is complete (libzip's zip_close), so a failed export leaves nothing behind.
//
//   vl::online::ZipWriter z("study.jzip");        // refuses an existing directory
//   z.add_bytes("study.jas", text);
//   z.add_file("visemelab_xyz/clips/ab12.mp4", "stim/bin.mp4");
//   z.commit();                                    // nothing exists at the target before this
//   auto entries = vl::online::read_zip("results.zip");   // name -> bytes, files only
#pragma once
#include <filesystem>
#include <map>
#include <string>
#include <string_view>

namespace vl::online {

class ZipWriter {
 public:
  explicit ZipWriter(std::filesystem::path target);
  ~ZipWriter();   // without commit(): discards everything
  ZipWriter(const ZipWriter&) = delete;
  ZipWriter& operator=(const ZipWriter&) = delete;

  /// Entry `name` ('/'-separated, relative) with these bytes. Throws InputError on a duplicate.
  void add_bytes(const std::string& name, std::string_view bytes);
  /// Entry `name` with the content of `file` (read now, so later changes do not leak in).
  void add_file(const std::string& name, const std::filesystem::path& file);
  /// Writes the archive and renames it onto the target.
  void commit();

 private:
  std::filesystem::path target_, temp_;
  void* zip_ = nullptr;   // zip_t*
  std::map<std::string, bool> names_;
};

/// Every file entry of a zip archive (directories left out), keyed by its name. Throws
/// InputError naming the file if it is not a readable zip archive.
std::map<std::string, std::string> read_zip(const std::filesystem::path& path);

}  // namespace vl::online
