#include "hopsim/atomic_file.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "hopsim/errors.hpp"

namespace hopsim {

namespace fs = std::filesystem;

AtomicOutputFile::AtomicOutputFile(std::string path) : path_(std::move(path)) {
  std::error_code error;
  auto status = fs::status(path_, error);
  direct_ = !error && fs::exists(status) && !fs::is_regular_file(status);
  if (!error && fs::is_directory(status)) throw EnvironmentError(path_ + ": is a directory, cannot write a file there");
  temporary_ = direct_ ? path_ : path_ + ".tmp-" + std::to_string(::getpid());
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
  if (!direct_ && std::rename(temporary_.c_str(), path_.c_str()) != 0) {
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
  AtomicOutputFile file(path);
  std::fwrite(text.data(), 1, text.size(), file.stream());
  file.commit();
}

}  // namespace hopsim
