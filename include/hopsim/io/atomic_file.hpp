// An output file that appears whole or not at all: written under a temporary
// name beside the target and renamed on commit. Devices, descriptors and
// pipes (/dev/stdout, /dev/full, /proc/self/fd/N, a FIFO) are written directly.
#pragma once

#include <cstdint>
#include <cstdio>
#include <span>
#include <string>

namespace hopsim {

class AtomicOutputFile {
 public:
  explicit AtomicOutputFile(std::string path);  // throws EnvironmentError naming the path
  ~AtomicOutputFile();                          // removes the temporary unless committed
  AtomicOutputFile(const AtomicOutputFile&) = delete;
  AtomicOutputFile& operator=(const AtomicOutputFile&) = delete;

  std::FILE* stream() { return stream_; }
  const std::string& path() const { return path_; }
  // The file written until commit (the path itself when written in place),
  // for a program that writes the output by name (ffmpeg): commit renames it.
  const std::string& temporary_path() const { return temporary_; }
  void commit();  // flush, close, rename; throws EnvironmentError (e.g. disk full)
  // Closes and keeps what was written so far under the final name (an interrupted run's log).
  void commit_partial() noexcept;

 private:
  std::string path_;       // as the user gave it (for messages)
  std::string target_;     // what is replaced on commit: the path with links resolved
  std::string temporary_;
  std::FILE* stream_ = nullptr;
  bool direct_ = false;
};

// Writes text to path atomically (JSON summaries, tables).
void write_file_atomically(const std::string& path, const std::string& text);
// Writes bytes to path atomically (PNG files).
void write_file_atomically(const std::string& path, std::span<const std::uint8_t> bytes);

}  // namespace hopsim
