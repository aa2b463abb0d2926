// Writes rendered frames off the stepping thread: PNG files
// (DIR/frame_000001.png onward) encoded by writer threads, and optionally an
// MP4 through an ffmpeg pipe. A bounded queue keeps memory flat: submit()
// waits while the writers are behind.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "hopsim/io/atomic_file.hpp"

namespace hopsim {

struct FrameWriterOptions {
  std::string frames_dir;  // PNG frames go here; empty: no PNGs
  std::string video_path;  // MP4 (H.264) through ffmpeg; empty: no video
  int width = 640;         // px
  int height = 480;        // px
  double fps = 30;         // frames per second of video
  int png_threads = 2;     // PNG encoder threads, 1..2
  int queue_frames = 6;    // frames waiting per consumer before submit() blocks
};

struct FrameWriterStats {
  int frames = 0;         // frames submitted and written
  double encode_s = 0;    // s, CPU time of the writer threads encoding and writing, summed
};

class FrameWriter {
 public:
  // Throws EnvironmentError "--video: ffmpeg not found on PATH" unless an
  // executable ffmpeg is on PATH. Call before the run starts.
  static void check_ffmpeg_available();

  // Starts the writer threads and, for video, ffmpeg writing the temporary of
  // an AtomicOutputFile for video_path (a link stays a link). Throws
  // EnvironmentError if the video cannot be created or ffmpeg cannot start.
  explicit FrameWriter(FrameWriterOptions options);
  // Stops without finishing: the video's temporary file is removed.
  ~FrameWriter();

  FrameWriter(const FrameWriter&) = delete;
  FrameWriter& operator=(const FrameWriter&) = delete;

  // A buffer for the next frame: one the writers are done with (already the
  // right size), or an empty one. Reusing buffers saves a megabyte of page
  // faults per frame.
  std::vector<std::uint8_t> take_buffer();

  // Queues one frame (width x height x 3 bytes, rows top to bottom); frames
  // are numbered in submission order from 1. Rethrows, as EnvironmentError,
  // the first error of a writer thread.
  void submit(std::vector<std::uint8_t> rgb);

  // Waits until every frame is written, closes ffmpeg and renames the video
  // into place. Rethrows the first writer error. Call once.
  FrameWriterStats finish();

 private:
  // One submitted frame, shared by the PNG and video consumers.
  struct Frame {
    std::vector<std::uint8_t> rgb;
    std::atomic<int> consumers_left{0};  // the last one returns rgb to spare_buffers_
  };
  struct Job {
    int index = 0;  // 0-based frame number
    std::shared_ptr<Frame> frame;
  };
  // One consumer group's queue; push waits while it is full.
  struct JobQueue {
    std::deque<Job> jobs;
    std::condition_variable changed;
    bool closed = false;  // no more jobs will come
  };

  void run_png_writer(int thread_slot);
  void run_video_writer();
  bool push(JobQueue& queue, Job job);          // false once a writer has failed
  bool pop(JobQueue& queue, Job& job);          // false when closed and drained, or failed
  void release(Job& job);                       // a consumer is done with the job's frame
  void record_failure(std::exception_ptr error);
  void stop_threads();
  void rethrow_failure();

  FrameWriterOptions options_;
  std::mutex mutex_;                  // guards the queues, spare buffers, failure_ and failed_
  JobQueue png_queue_;
  JobQueue video_queue_;
  std::vector<std::vector<std::uint8_t>> spare_buffers_;  // written frames' memory, for reuse
  std::exception_ptr failure_;        // first writer error
  bool failed_ = false;
  int next_index_ = 0;                // frames submitted so far
  std::vector<double> thread_cpu_s_;  // s, CPU time per writer thread (png..., video)
  std::vector<std::thread> threads_;
  std::FILE* ffmpeg_ = nullptr;       // pipe to ffmpeg's stdin, owned
  std::unique_ptr<AtomicOutputFile> video_file_;  // what ffmpeg writes, renamed into place by finish()
  bool finished_ = false;
};

}  // namespace hopsim
