// The interactive window of a run: each state the run reaches is offered
// here; the session paces it to the wall clock, shows it through the same
// OSMesa renderer the frames use, and answers the mouse and the keys
// (camera_control, window_keys). It only observes: what it returns tells the
// run whether to go on, start again or stop, never what the physics does.
#pragma once

#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "hopsim/render/camera.hpp"
#include "hopsim/render/frame_writer.hpp"
#include "hopsim/render/renderer.hpp"
#include "hopsim/window/camera_control.hpp"
#include "hopsim/window/command_keys.hpp"
#include "hopsim/window/realtime_pacer.hpp"
#include "hopsim/window/window_keys.hpp"
#include "hopsim/window/window_overlay.hpp"
#include "hopsim/window/x11_window.hpp"

namespace hopsim {

struct WindowOptions {
  std::string title = "HopSim";
  RenderOptions render;           // size, textures, shadows at the start
  CameraRig camera;               // the viewpoint at the start
  Vec3 camera_origin = Vec3::Zero();  // m, added to a following rig's offset to print it as --camera
  double realtime_factor = 1;     // simulated s per wall s, > 0
  bool start_paused = false;      // --pause
  std::string frames_dir = "window_frames";  // where Ctrl-W writes PNG frames
  std::FILE* messages = stdout;   // Ctrl-V's viewpoint, pauses and steps are printed here
  const volatile std::sig_atomic_t* interrupt = nullptr;  // non-zero: stop waiting (a signal came)
  MotionCommand command;          // the run's command at the start: what the command keys change
  CommandLimits command_limits;   // the starting gait's
  double robot_mass = 0;          // kg, the whole robot's: p's push is in proportion to it
  int dim = 3;                    // the robot's: p pushes sideways in 3D, forward in 2D
  // The gaits 1-3 may switch to (RobotSpec::gait_controllers), each with its
  // own speed limits: the keys use them from the switch on.
  std::vector<std::pair<std::string, CommandLimits>> switchable_gaits;
};

enum class WindowVerdict { Continue, Restart, Quit };

struct WindowStats {
  long frames = 0;            // frames shown
  long running_intervals = 0; // gaps between two frames shown while running (not paused)
  double running_s = 0;       // s of wall time those gaps add up to
  double drawing_s = 0;       // s of wall time rendering frames and copying them to the window
  double frames_per_second() const { return running_s > 0 ? running_intervals / running_s : 0; }
  // Frames per second the machine could draw and copy, were they not paced to 60.
  double drawable_per_second() const { return drawing_s > 0 ? frames / drawing_s : 0; }
};

class WindowSession {
 public:
  // Opens the window (X11Window's errors) and the renderer (Renderer's).
  explicit WindowSession(const WindowOptions& options);
  ~WindowSession();

  // The state at simulated time t: `scene` builds its scene when a frame is
  // drawn. Waits until t is due on the wall clock, and while paused; after a
  // fall (status.fell) until the user restarts or quits. Once it has
  // returned Quit it returns Quit at once.
  WindowVerdict offer(double t, const std::function<Scene()>& scene, const RunStatus& status);

  // The command the keys set since the last call, if any: the run follows it
  // from its next step. The session only proposes; the run applies.
  std::optional<MotionCommand> take_command();
  // The push p asked for since the last call, if any (its at_s is 0: the run starts it now).
  std::optional<Push> take_push();
  // The gait a gait key asked for since the last call, if any.
  std::optional<std::string> take_gait();

  // Writes the frames Ctrl-W queued; rethrows the writer's error.
  WindowStats finish();

 private:
  using Clock = std::chrono::steady_clock;
  double now() const;  // s since the window opened
  void handle(const WindowEvent& event, const Scene& scene);
  void act(WindowAction action, const Scene& scene);
  void present(const Scene& scene, const RunStatus& status, bool running);
  void print_viewpoint(const Scene& scene);
  void toggle_frame_writing();
  void rebuild_renderer();
  bool interrupted() const { return options_.interrupt && *options_.interrupt; }

  WindowOptions options_;
  X11Window window_;
  std::unique_ptr<Renderer> renderer_;
  std::vector<std::uint8_t> rgb_;  // the last frame drawn
  CameraRig rig_;
  PointerDrag drag_;
  RealtimePacer pacer_;
  Clock::time_point opened_;
  bool paused_ = false;
  bool step_once_ = false;       // Ctrl-O: let one state through, then pause again
  bool show_help_ = false;
  bool show_status_ = true;
  bool view_changed_ = false;    // redraw while paused
  WindowVerdict verdict_ = WindowVerdict::Continue;
  double last_t_ = -1;           // s, the last state offered
  double next_frame_at_ = 0;     // s of wall time
  long frames_ = 0;
  double last_running_frame_ = -1;  // s of wall time; -1: the last frame was not shown running
  double last_frame_at_ = 0;     // s of wall time, when the last frame was on screen
  long running_intervals_ = 0;
  double running_s_ = 0;         // s
  double drawing_s_ = 0;         // s
  long fps_frames_ = 0;          // frames since fps_since_
  double fps_since_ = 0;         // s
  double fps_ = 0;               // frames per wall second, measured
  std::unique_ptr<FrameWriter> frame_writer_;  // Ctrl-W, once started
  bool writing_frames_ = false;
  MotionCommand live_command_;                    // the command as the keys left it
  std::optional<MotionCommand> pending_command_;  // set by a key, not yet taken by the run
  std::optional<Push> pending_push_;              // set by p, not yet taken by the run
  std::optional<std::string> pending_gait_;       // set by 1-3, not yet taken by the run
  CommandLimits limits_;                          // the speed keys' limits: the last chosen gait's
  double last_yaw_ = 0;                           // rad, the body's in the last state offered
};

}  // namespace hopsim
