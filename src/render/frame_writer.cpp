#include "hopsim/render/frame_writer.hpp"

#include <pthread.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <numeric>
#include <stdexcept>
#include <string_view>
#include <system_error>

#include "hopsim/core/errors.hpp"
#include "hopsim/render/png_encoder.hpp"
#include "hopsim/io/data_paths.hpp"
#include "hopsim/io/number_format.hpp"
#include "hopsim/io/thread_clock.hpp"

namespace hopsim {

namespace {

// frame_000001.png for frame index 0.
std::string frame_path(const std::string& directory, int index) {
  std::array<char, 32> name{};
  std::snprintf(name.data(), name.size(), "frame_%06d.png", index + 1);
  return directory + "/" + name.data();
}

// Quotes for /bin/sh: inside single quotes only ' itself needs care.
std::string shell_quoted(std::string_view text) {
  std::string quoted = "'";
  for (char c : text) {
    if (c == '\'') {
      quoted += "'\\''";
    } else {
      quoted += c;
    }
  }
  return quoted + "'";
}

// Writer threads must not die from SIGPIPE when ffmpeg exits early; with
// the signal blocked in this thread only, the write fails with EPIPE instead.
void block_sigpipe_in_this_thread() {
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);
}

std::exception_ptr as_environment_error(std::string_view context) {
  try {
    throw;
  } catch (const EnvironmentError&) {
    return std::current_exception();
  } catch (const std::exception& error) {
    return std::make_exception_ptr(EnvironmentError(std::string(context) + ": " + error.what()));
  } catch (...) {
    return std::make_exception_ptr(EnvironmentError(std::string(context) + ": unknown error"));
  }
}

}  // namespace

void FrameWriter::check_ffmpeg_available() {
  if (!program_on_path("ffmpeg")) throw EnvironmentError("--video: ffmpeg not found on PATH");
}

FrameWriter::FrameWriter(FrameWriterOptions options) : options_(std::move(options)) {
  if (options_.width <= 0 || options_.height <= 0 || !(options_.fps > 0)) {
    throw std::invalid_argument("FrameWriter: width, height and fps must be positive");
  }
  options_.png_threads = std::clamp(options_.png_threads, 1, 2);
  options_.queue_frames = std::max(options_.queue_frames, 1);
  const bool writes_frames = !options_.frames_dir.empty();
  const bool writes_video = !options_.video_path.empty();
  thread_cpu_s_.assign(options_.png_threads + 1, 0.0);

  if (writes_video) {
    try {
      video_file_ = std::make_unique<AtomicOutputFile>(options_.video_path);
    } catch (const EnvironmentError& error) {
      throw EnvironmentError(std::string("--video ") + error.what());
    }
    // "-f mp4" because the temporary name does not end in .mp4; -y because it exists (empty).
    const std::string command =
        "ffmpeg -y -loglevel error -f rawvideo -pix_fmt rgb24 -s " +
        std::to_string(options_.width) + "x" + std::to_string(options_.height) + " -r " +
        shortest_decimal(options_.fps) + " -i - -c:v libx264 -pix_fmt yuv420p -f mp4 " +
        shell_quoted(video_file_->temporary_path());
    ffmpeg_ = popen(command.c_str(), "we");  // e: our end of the pipe is close-on-exec
    if (ffmpeg_ == nullptr) {
      throw EnvironmentError("--video " + options_.video_path +
                             ": cannot start ffmpeg: " + std::generic_category().message(errno));
    }
    // Unbuffered: every frame goes straight into the pipe and nothing is
    // left for pclose to flush.
    std::setvbuf(ffmpeg_, nullptr, _IONBF, 0);
  }
  try {
    if (writes_frames) {
      for (int slot = 0; slot < options_.png_threads; ++slot) {
        threads_.emplace_back([this, slot] { run_png_writer(slot); });
      }
    }
    if (writes_video) threads_.emplace_back([this] { run_video_writer(); });
  } catch (...) {
    stop_threads();
    throw;
  }
}

FrameWriter::~FrameWriter() {
  if (finished_) return;
  stop_threads();  // then video_file_ removes ffmpeg's unfinished file
}

void FrameWriter::stop_threads() {
  {
    std::lock_guard lock(mutex_);
    failed_ = true;  // writers stop at their next job; no error is recorded
    png_queue_.changed.notify_all();
    video_queue_.changed.notify_all();
  }
  for (std::thread& thread : threads_) {
    if (thread.joinable()) thread.join();
  }
  if (ffmpeg_ != nullptr) {  // the video thread never started
    pclose(ffmpeg_);
    ffmpeg_ = nullptr;
  }
}

bool FrameWriter::push(JobQueue& queue, Job job) {
  std::unique_lock lock(mutex_);
  queue.changed.wait(lock, [&] {
    return failed_ || queue.jobs.size() < static_cast<std::size_t>(options_.queue_frames);
  });
  if (failed_) return false;
  queue.jobs.push_back(std::move(job));
  queue.changed.notify_all();
  return true;
}

bool FrameWriter::pop(JobQueue& queue, Job& job) {
  std::unique_lock lock(mutex_);
  queue.changed.wait(lock, [&] { return failed_ || queue.closed || !queue.jobs.empty(); });
  if (failed_ || queue.jobs.empty()) return false;
  job = std::move(queue.jobs.front());
  queue.jobs.pop_front();
  queue.changed.notify_all();  // room for a waiting submit()
  return true;
}

void FrameWriter::release(Job& job) {
  if (job.frame == nullptr) return;
  if (job.frame->consumers_left.fetch_sub(1) == 1) {
    std::lock_guard lock(mutex_);
    // Enough spares for every frame that can be in flight; more would only hold memory.
    if (spare_buffers_.size() < static_cast<std::size_t>(2 * options_.queue_frames + 2)) {
      spare_buffers_.push_back(std::move(job.frame->rgb));
    }
  }
  job.frame.reset();
}

std::vector<std::uint8_t> FrameWriter::take_buffer() {
  std::lock_guard lock(mutex_);
  if (spare_buffers_.empty()) return {};
  std::vector<std::uint8_t> buffer = std::move(spare_buffers_.back());
  spare_buffers_.pop_back();
  return buffer;
}

void FrameWriter::record_failure(std::exception_ptr error) {
  std::lock_guard lock(mutex_);
  if (failure_ == nullptr) failure_ = std::move(error);
  failed_ = true;
  png_queue_.changed.notify_all();
  video_queue_.changed.notify_all();
}

void FrameWriter::rethrow_failure() {
  std::exception_ptr failure;
  {
    std::lock_guard lock(mutex_);
    failure = failure_;
  }
  if (failure != nullptr) std::rethrow_exception(failure);
}

void FrameWriter::run_png_writer(int thread_slot) {
  PngEncoder encoder;  // keeps its scratch memory from frame to frame
  Job job;
  while (pop(png_queue_, job)) {
    const double started = thread_cpu_seconds();
    try {
      encoder.write(frame_path(options_.frames_dir, job.index), options_.width, options_.height,
                    job.frame->rgb);
    } catch (...) {
      release(job);
      record_failure(as_environment_error("--frames " + options_.frames_dir));
      return;
    }
    thread_cpu_s_[thread_slot] += thread_cpu_seconds() - started;
    release(job);
  }
}

void FrameWriter::run_video_writer() {
  block_sigpipe_in_this_thread();
  std::FILE* pipe = ffmpeg_;
  double& cpu_s = thread_cpu_s_.back();
  Job job;
  bool write_failed = false;
  while (!write_failed && pop(video_queue_, job)) {
    const double started = thread_cpu_seconds();
    const std::vector<std::uint8_t>& rgb = job.frame->rgb;
    if (std::fwrite(rgb.data(), 1, rgb.size(), pipe) != rgb.size()) write_failed = true;
    cpu_s += thread_cpu_seconds() - started;
    release(job);
  }
  // Closed here, with SIGPIPE blocked; pclose also waits for ffmpeg to finish the file.
  const int status = pclose(pipe);
  {
    std::lock_guard lock(mutex_);
    ffmpeg_ = nullptr;
  }
  if (write_failed || status != 0) {
    std::string reason = "ffmpeg stopped accepting frames";
    if (!write_failed) {
      reason = WIFEXITED(status) ? "ffmpeg failed with exit status " +
                                       std::to_string(WEXITSTATUS(status))
                                 : std::string("ffmpeg was killed");
    }
    record_failure(std::make_exception_ptr(
        EnvironmentError("--video " + options_.video_path + ": " + reason)));
  }
}

void FrameWriter::submit(std::vector<std::uint8_t> rgb) {
  if (finished_) throw std::logic_error("FrameWriter::submit after finish");
  if (rgb.size() != static_cast<std::size_t>(options_.width) * options_.height * 3) {
    throw std::invalid_argument("FrameWriter::submit: frame is not width x height x 3 bytes");
  }
  rethrow_failure();
  const bool writes_frames = !options_.frames_dir.empty();
  const bool writes_video = !options_.video_path.empty();
  auto frame = std::make_shared<Frame>();
  frame->rgb = std::move(rgb);
  frame->consumers_left = (writes_frames ? 1 : 0) + (writes_video ? 1 : 0);
  const int index = next_index_++;
  if ((writes_frames && !push(png_queue_, {index, frame})) ||
      (writes_video && !push(video_queue_, {index, frame}))) {
    rethrow_failure();
  }
}

FrameWriterStats FrameWriter::finish() {
  if (finished_) throw std::logic_error("FrameWriter::finish called twice");
  {
    std::lock_guard lock(mutex_);
    png_queue_.closed = true;
    video_queue_.closed = true;
    png_queue_.changed.notify_all();
    video_queue_.changed.notify_all();
  }
  for (std::thread& thread : threads_) thread.join();
  threads_.clear();
  finished_ = true;

  if (failure_ != nullptr) {
    video_file_.reset();  // removes ffmpeg's unfinished file
    std::rethrow_exception(failure_);
  }
  if (video_file_ != nullptr) {
    try {
      video_file_->commit();
    } catch (const EnvironmentError& error) {
      throw EnvironmentError(std::string("--video ") + error.what());
    }
  }
  FrameWriterStats stats;
  stats.frames = next_index_;
  stats.encode_s = std::accumulate(thread_cpu_s_.begin(), thread_cpu_s_.end(), 0.0);
  return stats;
}

}  // namespace hopsim
