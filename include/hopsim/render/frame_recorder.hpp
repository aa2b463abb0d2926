// What a robot executable uses to turn a run into frames: decides which
// physics steps are frames, renders them and hands them to a FrameWriter.
//
// Frame timing. Frame i (i = 0, 1, 2, ...) shows the state at t = i / fps. A
// caller stepping physics at dt offers every state it reaches, t = 0, dt,
// 2 dt, ... up to and including the final one, and records frame i at the
// first state with t >= i / fps - dt / 2 (the state nearest to i / fps,
// robust to rounding in t). A run of duration D has exactly
// frame_count(D, fps) = floor(D * fps + 1e-9) frames: at 30 fps a 2 s run
// gives frames t = 0 .. 59/30; the state at t = 2.0 is not a frame.
//
//   FrameRecorder::validate(options);           // before the run; may throw
//   FrameRecorder recorder(options);
//   for (each state at time t, stepping by dt)
//     while (recorder.due(t, dt)) recorder.record(scene_now());
//   FrameStats stats = recorder.finish();
#pragma once

#include <limits>
#include <string>
#include <string_view>
#include <utility>

#include "hopsim/render/frame_writer.hpp"
#include "hopsim/render/renderer.hpp"
#include "hopsim/render/scene.hpp"

namespace hopsim {

struct FrameRecorderOptions {
  std::string frames_dir;     // --frames DIR: PNG sequence frame_000001.png...; empty: none
  std::string video_path;     // --video FILE.mp4 through ffmpeg; empty: none
  double fps = 30;            // frames per simulated second, (0, 1000]
  int width = 640;            // px
  int height = 480;           // px
  bool overwrite = false;     // --overwrite: allow a non-empty frames_dir
  bool textures = true;       // false: --no-textures
  bool shadows = true;        // false: --no-shadows
  CameraRig camera;           // from the robot file
  std::string textures_dir;   // ground.png and sky.png; empty: the source tree's textures/
  // s, simulated length of the run: no frame at or after it (see frame_count).
  double duration = std::numeric_limits<double>::infinity();

  bool records() const { return !frames_dir.empty() || !video_path.empty(); }
};

struct FrameStats {
  int frames = 0;       // frames rendered and written
  double render_s = 0;  // s, wall time rendering and reading pixels back (stepping thread)
  double encode_s = 0;  // s, CPU time the writer threads spent encoding, summed
};

class FrameRecorder {
 public:
  // Parses "640x480". Throws InputError naming `option` for malformed text
  // ("abc", "640x", "0x0") and for sizes OSMesa cannot allocate.
  static std::pair<int, int> parse_size(std::string_view text,
                                        std::string_view option = "--size");

  // floor(duration * fps + 1e-9): frames in a run of `duration` s.
  static int frame_count(double duration, double fps);

  // Checks everything before the simulation starts and before anything is
  // written: fps, size, --video's extension and ffmpeg, the textures, and
  // finally creates frames_dir (with parents), refusing a non-empty one
  // unless overwrite. InputError for bad options, EnvironmentError for the
  // environment (directory cannot be created, ffmpeg or a texture missing).
  static void validate(const FrameRecorderOptions& options);

  // Creates the renderer and the writer. Call validate() first.
  explicit FrameRecorder(const FrameRecorderOptions& options);

  // Whether the next frame is due at the state of time t (s) reached with
  // physics step `step` (s). Loop on it when fps > 1 / step.
  bool due(double t, double step) const;
  int next_frame() const { return next_frame_; }  // index of the next frame to record

  // Renders `scene` as the next frame and queues it for writing.
  void record(const Scene& scene);

  // Waits for the writers; rethrows their errors as EnvironmentError.
  FrameStats finish();

 private:
  FrameRecorderOptions options_;
  int frame_limit_ = 0;  // frames in the run; INT_MAX when unbounded
  int next_frame_ = 0;
  double render_s_ = 0;  // s
  Renderer renderer_;
  FrameWriter writer_;
};

}  // namespace hopsim
