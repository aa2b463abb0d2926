#include "hopsim/io/atomic_file.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "hopsim/core/errors.hpp"

namespace hopsim {

namespace fs = std::filesystem;

namespace {

// Devices and descriptors (/dev/stdout, /dev/full, /proc/self/fd/N, a FIFO)
// are written in place: renaming a temporary onto them would replace the
// device or the link instead of writing through it.
bool write_in_place(const std::string& path, const fs::path& resolved) {
  std::error_code error;
  for (const char* prefix : {"/dev/", "/proc/"}) {
    if (path.rfind(prefix, 0) == 0 || resolved.string().rfind(prefix, 0) == 0) return true;
  }
  auto status = fs::status(resolved, error);
  return !error && fs::exists(status) && !fs::is_regular_file(status);
}

}  // namespace

AtomicOutputFile::AtomicOutputFile(std::string path) : path_(std::move(path)) {
  std::error_code error;
  if (fs::is_directory(path_, error)) throw EnvironmentError(path_ + ": is a directory, cannot write a file there");
  // A link to a regular file: write beside its target and rename onto the
  // target, so the link stays a link.
  fs::path resolved = path_;
  for (int hops = 0; hops < 8 && fs::is_symlink(resolved, error); ++hops) {
    fs::path link = fs::read_symlink(resolved, error);
    if (error) break;
    resolved = link.is_absolute() ? link : resolved.parent_path() / link;
  }
  resolved = resolved.lexically_normal();
  direct_ = write_in_place(path_, resolved);
  target_ = direct_ ? path_ : resolved.string();
  temporary_ = direct_ ? path_ : target_ + ".tmp-" + std::to_string(::getpid());
  stream_ = std::fopen(temporary_.c_str(), "wb");
  if (!stream_) throw EnvironmentError(path_ + ": cannot create (" + std::string(std::strerror(errno)) + ")");
  static_cast<void>(std::setvbuf(stream_, nullptr, _IOFBF, 1 << 16));
}

AtomicOutputFile::~AtomicOutputFile() {
  if (stream_) {
    std::fclose(stream_);
    if (!direct_) std::remove(temporary_.c_str());
  }
}

void AtomicOutputFile::commit() {
  bool failed = std::ferror(stream_) != 0;
  failed = std::fflush(stream_) != 0 || failed;
  int saved = errno;
  failed = std::fclose(stream_) != 0 || failed;
  if (failed && !saved) saved = errno;
  stream_ = nullptr;
  if (failed) {
    if (!direct_) std::remove(temporary_.c_str());
    throw EnvironmentError(path_ + ": write failed (" + std::string(std::strerror(saved ? saved : EIO)) + ")");
  }
  if (!direct_ && std::rename(temporary_.c_str(), target_.c_str()) != 0) {
    int rename_error = errno;
    std::remove(temporary_.c_str());
    throw EnvironmentError(path_ + ": cannot rename into place (" + std::string(std::strerror(rename_error)) + ")");
  }
}

void AtomicOutputFile::commit_partial() noexcept {
  try {
    commit();
  } catch (...) {
  }
}

void write_file_atomically(const std::string& path, const std::string& text) {
  write_file_atomically(path, std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
}

void write_file_atomically(const std::string& path, std::span<const std::uint8_t> bytes) {
  AtomicOutputFile file(path);
  std::fwrite(bytes.data(), 1, bytes.size(), file.stream());  // a failure shows in commit()
  file.commit();
}

}  // namespace hopsim
