#include "visemelab/online/zip_archive.hpp"

#include <zip.h>

#include <cstdio>
#include <cstdlib>
#include <vector>

#include "visemelab/common/atomic_file.hpp"
#include "visemelab/common/error.hpp"

namespace vl::online {
namespace {

zip_t* handle(void* p) { return static_cast<zip_t*>(p); }

std::string zip_message(zip_t* z) { return z ? zip_strerror(z) : "unknown libzip error"; }

}  // namespace

ZipWriter::ZipWriter(std::filesystem::path target) : target_(std::move(target)) {
  if (std::filesystem::is_directory(target_)) throw InputError(target_.string(), "is a directory, expected an archive file to write");
  temp_ = target_;
  temp_ += ".partial";
  std::filesystem::remove(temp_);
  int error = 0;
  zip_ = zip_open(temp_.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &error);
  if (!zip_) {
    zip_error_t e;
    zip_error_init_with_code(&e, error);
    const std::string text = zip_error_strerror(&e);
    zip_error_fini(&e);
    throw InputError(target_.string(), "cannot create archive: " + text);
  }
}

ZipWriter::~ZipWriter() {
  if (zip_) zip_discard(handle(zip_));
  std::error_code ignored;
  std::filesystem::remove(temp_, ignored);
}

void ZipWriter::add_bytes(const std::string& name, std::string_view bytes) {
  if (!names_.emplace(name, true).second) throw InputError(target_.string(), "two entries named '" + name + "'");
  // libzip reads the buffer at zip_close(); it owns a copy (freep = 1).
  void* copy = std::malloc(bytes.empty() ? 1 : bytes.size());
  if (!copy) throw std::bad_alloc();
  if (!bytes.empty()) std::copy(bytes.begin(), bytes.end(), static_cast<char*>(copy));
  zip_source_t* src = zip_source_buffer(handle(zip_), copy, bytes.size(), 1);
  if (!src) {
    std::free(copy);
    throw std::runtime_error(target_.string() + ": " + zip_message(handle(zip_)));
  }
  const zip_int64_t index = zip_file_add(handle(zip_), name.c_str(), src, ZIP_FL_ENC_UTF_8);
  if (index < 0) {
    zip_source_free(src);
    throw std::runtime_error(target_.string() + ": " + name + ": " + zip_message(handle(zip_)));
  }
  // A fixed time stamp: the same study gives the same archive bytes.
  zip_file_set_mtime(handle(zip_), static_cast<zip_uint64_t>(index), 315532800 + 86400, 0);
  // Clips are already compressed; deflating them again costs time for nothing.
  const bool media = name.ends_with(".mp4") || name.ends_with(".wav") || name.ends_with(".m4a");
  zip_set_file_compression(handle(zip_), static_cast<zip_uint64_t>(index), media ? ZIP_CM_STORE : ZIP_CM_DEFLATE, 0);
}

void ZipWriter::add_file(const std::string& name, const std::filesystem::path& file) {
  add_bytes(name, read_file(file));
}

void ZipWriter::commit() {
  if (zip_close(handle(zip_)) != 0) {
    const std::string text = zip_message(handle(zip_));
    throw std::runtime_error(target_.string() + ": writing the archive failed: " + text);
  }
  zip_ = nullptr;
  std::filesystem::rename(temp_, target_);
}

std::map<std::string, std::string> read_zip(const std::filesystem::path& path) {
  int error = 0;
  zip_t* z = zip_open(path.c_str(), ZIP_RDONLY, &error);
  if (!z) throw InputError(path.string(), "not a readable zip archive (libzip error " + std::to_string(error) + ")");
  std::map<std::string, std::string> out;
  const zip_int64_t n = zip_get_num_entries(z, 0);
  for (zip_int64_t i = 0; i < n; ++i) {
    zip_stat_t st;
    if (zip_stat_index(z, static_cast<zip_uint64_t>(i), 0, &st) != 0) continue;
    const std::string name = st.name;
    if (name.empty() || name.back() == '/') continue;
    zip_file_t* f = zip_fopen_index(z, static_cast<zip_uint64_t>(i), 0);
    if (!f) {
      zip_close(z);
      throw InputError(path.string(), "entry '" + name + "' cannot be read");
    }
    std::string bytes(static_cast<std::size_t>(st.size), '\0');
    const zip_int64_t got = bytes.empty() ? 0 : zip_fread(f, bytes.data(), st.size);
    zip_fclose(f);
    if (got != static_cast<zip_int64_t>(st.size)) {
      zip_close(z);
      throw InputError(path.string(), "entry '" + name + "' is damaged");
    }
    out.emplace(name, std::move(bytes));
  }
  zip_discard(z);
  return out;
}

}  // namespace vl::online
