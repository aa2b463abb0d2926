#include "hopsim/window/window_session.hpp"

#include <algorithm>
#include <numbers>
#include <filesystem>
#include <optional>

#include "hopsim/core/errors.hpp"
#include "hopsim/io/number_format.hpp"
#include "hopsim/spec/gait.hpp"
#include "hopsim/window/window_keys.hpp"

namespace hopsim {

namespace {

constexpr double kFrameInterval = 1.0 / 60;  // s of wall time between frames while running
constexpr double kPausedWait = 0.05;         // s, longest wait for an event while paused
constexpr double kLateness = 0.002;          // s behind its due time that makes a state late
constexpr double kLongestFrameGap = 0.1;     // s of wall time without a frame while catching up
constexpr double kMinFactor = 1.0 / 64;
constexpr double kMaxFactor = 64;

// The current viewpoint as Camera, for the drag functions: a following rig's xyz is its offset.
Camera rig_view(const CameraRig& rig) { return {rig.xyz, rig.hpr}; }

std::string joined(const Vec3& xyz, const Vec3& hpr) {
  std::string text;
  for (double v : {xyz[0], xyz[1], xyz[2], hpr[0], hpr[1], hpr[2]}) {
    if (!text.empty()) text += ',';
    text += shortest_decimal(v);
  }
  return text;
}

}  // namespace

WindowSession::WindowSession(const WindowOptions& options)
    : options_(options),
      window_(options.render.width, options.render.height, options.title),
      renderer_(std::make_unique<Renderer>(options.render)),
      rig_(options.camera),
      pacer_(options.realtime_factor),
      opened_(Clock::now()),
      paused_(options.start_paused),
      live_command_(options.command),
      limits_(options.command_limits) {}

std::optional<MotionCommand> WindowSession::take_command() {
  std::optional<MotionCommand> taken;
  taken.swap(pending_command_);
  return taken;
}

std::optional<Push> WindowSession::take_push() {
  std::optional<Push> taken;
  taken.swap(pending_push_);
  return taken;
}

std::optional<std::string> WindowSession::take_gait() {
  std::optional<std::string> taken;
  taken.swap(pending_gait_);
  return taken;
}

WindowSession::~WindowSession() = default;

double WindowSession::now() const { return std::chrono::duration<double>(Clock::now() - opened_).count(); }

void WindowSession::rebuild_renderer() {
  renderer_.reset();  // one context at a time
  renderer_ = std::make_unique<Renderer>(options_.render);
}

void WindowSession::print_viewpoint(const Scene& scene) {
  const Camera camera = camera_for(rig_, scene);
  const Vec3 start = rig_.follow ? Vec3(rig_.xyz + options_.camera_origin) : rig_.xyz;
  std::fprintf(options_.messages, "Viewpoint = (%s)\n", joined(camera.xyz, camera.hpr).c_str());
  std::fprintf(options_.messages, "--camera %s%s\n", joined(start, rig_.hpr).c_str(),
               rig_.follow ? "" : " --camera-fixed");
  std::fflush(options_.messages);
}

void WindowSession::toggle_frame_writing() {
  if (writing_frames_) {
    writing_frames_ = false;
    std::fprintf(options_.messages, "frames: stopped writing into %s\n", options_.frames_dir.c_str());
    std::fflush(options_.messages);
    return;
  }
  if (!frame_writer_) {
    namespace fs = std::filesystem;
    std::error_code error;
    fs::create_directories(options_.frames_dir, error);
    if (error || !fs::is_directory(options_.frames_dir, error) || !fs::is_empty(options_.frames_dir, error)) {
      std::fprintf(stderr, "Ctrl-W: %s must be an empty or new directory (--window-frames DIR); not writing frames\n",
                   options_.frames_dir.c_str());
      return;
    }
    FrameWriterOptions writer;
    writer.frames_dir = options_.frames_dir;
    writer.width = options_.render.width;
    writer.height = options_.render.height;
    frame_writer_ = std::make_unique<FrameWriter>(writer);
  }
  writing_frames_ = true;
  std::fprintf(options_.messages, "frames: writing into %s\n", options_.frames_dir.c_str());
  std::fflush(options_.messages);
}

void WindowSession::act(WindowAction action, const Scene& scene) {
  view_changed_ = true;
  switch (action) {
    case WindowAction::None: view_changed_ = false; break;
    case WindowAction::ToggleTextures:
      options_.render.textures = !options_.render.textures;
      rebuild_renderer();
      break;
    case WindowAction::ToggleShadows:
      options_.render.shadows = !options_.render.shadows;
      rebuild_renderer();
      break;
    case WindowAction::TogglePause: paused_ = !paused_; break;
    case WindowAction::StepOnce: step_once_ = paused_; break;
    case WindowAction::PrintViewpoint: print_viewpoint(scene); break;
    case WindowAction::ToggleFrameWriting: toggle_frame_writing(); break;
    case WindowAction::Quit: verdict_ = WindowVerdict::Quit; break;
    case WindowAction::Restart:
      verdict_ = WindowVerdict::Restart;
      live_command_ = options_.command;  // the run starts again with its own command
      pending_command_.reset();
      pending_push_.reset();
      pending_gait_.reset();
      limits_ = options_.command_limits;
      break;
    case WindowAction::ToggleFollow: {
      // The view stays where it is; only what it is relative to changes.
      const Camera camera = camera_for(rig_, scene);
      rig_.follow = !rig_.follow;
      rig_.xyz = rig_.follow ? Vec3(camera.xyz - scene.focus) : camera.xyz;
      break;
    }
    case WindowAction::ToggleHelp: show_help_ = !show_help_; break;
    case WindowAction::ToggleOverlay: show_status_ = !show_status_; break;
    case WindowAction::Faster:
    case WindowAction::Slower: {
      const double factor = pacer_.factor() * (action == WindowAction::Faster ? 2 : 0.5);
      pacer_.set_factor(std::clamp(factor, kMinFactor, kMaxFactor), last_t_, now());
      std::fprintf(options_.messages, "real-time factor %s\n", shortest_decimal(pacer_.factor()).c_str());
      std::fflush(options_.messages);
      break;
    }
    case WindowAction::Push: {
      view_changed_ = false;
      pending_push_ = push_for_key(options_.robot_mass, last_yaw_, options_.dim, 0);
      const double impulse = pending_push_->force.norm() * pending_push_->duration_s;
      std::fprintf(options_.messages, "push %s N s %s\n", shortest_decimal(impulse).c_str(),
                   options_.dim == 3 ? "to the left" : "forward");
      std::fflush(options_.messages);
      break;
    }
    case WindowAction::ChooseGait1:
    case WindowAction::ChooseGait2:
    case WindowAction::ChooseGait3:
    case WindowAction::ChooseGait4: {
      view_changed_ = false;
      const std::string& gait = gaits().at(static_cast<size_t>(gait_key_index(action))).name;
      const auto& allowed = options_.switchable_gaits;
      const auto chosen = std::find_if(allowed.begin(), allowed.end(), [&](const auto& entry) { return entry.first == gait; });
      if (chosen != allowed.end()) {
        pending_gait_ = gait;
        std::fprintf(options_.messages, "gait %s at the next liftoff\n", gait.c_str());
        limits_ = chosen->second;
        // A faster command than the new gait allows is lowered now, so the keys step from what the robot is told.
        if (const auto clamped = command_within(live_command_, limits_)) {
          live_command_ = *clamped;
          pending_command_ = *clamped;
          std::fprintf(options_.messages, "%s (the %s's limit)\n",
                       command_change_message(live_command_, WindowAction::SpeedDown, limits_).c_str(), gait.c_str());
        }
      } else {
        std::string list;
        for (const auto& [name, unused] : allowed) list += (list.empty() ? "" : ", ") + name;
        std::fprintf(options_.messages, "gait %s: this robot does not switch to it (%s)\n", gait.c_str(),
                     list.empty() ? "it has no gaits" : ("it switches to " + list).c_str());
      }
      std::fflush(options_.messages);
      break;
    }
    case WindowAction::SpeedUp:
    case WindowAction::SpeedDown:
    case WindowAction::TurnLeft:
    case WindowAction::TurnRight:
    case WindowAction::ToggleTracking:
      view_changed_ = false;
      if (const auto next = command_after(live_command_, action, limits_)) {
        live_command_ = *next;
        pending_command_ = *next;
        std::fprintf(options_.messages, "%s\n",
                     command_change_message(live_command_, action, limits_).c_str());
        std::fflush(options_.messages);
      }
      break;
  }
}

void WindowSession::handle(const WindowEvent& event, const Scene& scene) {
  switch (event.kind) {
    case WindowEvent::Kind::KeyTyped:
      act(event.arrow ? action_for_arrow(*event.arrow) : action_for_key(event.key, event.ctrl), scene);
      break;
    case WindowEvent::Kind::ButtonDown: drag_ = press_button(drag_, event.button, event.x, event.y); break;
    case WindowEvent::Kind::ButtonUp: drag_ = release_button(drag_, event.button, event.x, event.y); break;
    case WindowEvent::Kind::PointerMoved: {
      const PointerMotion motion = move_pointer(drag_, rig_view(rig_), event.x, event.y);
      drag_ = motion.drag;
      if (drag_.buttons != 0) {
        rig_.xyz = motion.view.xyz;
        rig_.hpr = motion.view.hpr;
        view_changed_ = true;
      }
      break;
    }
    case WindowEvent::Kind::CloseRequested: verdict_ = WindowVerdict::Quit; break;
    case WindowEvent::Kind::Exposed: break;  // the window repainted itself from its back pixmap
  }
}

void WindowSession::present(const Scene& scene, const RunStatus& status, bool running) {
  const double started = now();
  renderer_->render(scene, camera_for(rig_, scene), rgb_);
  const double wall = now();
  ++fps_frames_;
  if (wall - fps_since_ >= 0.5) {
    fps_ = fps_frames_ / (wall - fps_since_);
    fps_frames_ = 0;
    fps_since_ = wall;
  }
  WindowText text;
  if (show_status_) {
    ViewStatus view;
    view.target_factor = pacer_.factor();
    view.achieved_factor = pacer_.achieved_factor();
    view.falling_behind = pacer_.falling_behind();
    view.frames_per_second = fps_;
    view.paused = paused_;
    view.writing_frames = writing_frames_;
    view.following = rig_.follow;
    text.status = overlay_lines(status, view);
  }
  if (show_help_) text.help = window_help_lines();
  window_.show(rgb_, text);
  drawing_s_ += now() - started;
  if (writing_frames_ && running) {
    std::vector<std::uint8_t> copy = frame_writer_->take_buffer();
    copy.assign(rgb_.begin(), rgb_.end());
    frame_writer_->submit(std::move(copy));
  }
  ++frames_;
  if (running && last_running_frame_ >= 0) {
    ++running_intervals_;
    running_s_ += wall - last_running_frame_;
  }
  last_running_frame_ = running ? wall : -1;
  last_frame_at_ = now();
}

WindowVerdict WindowSession::offer(double t, const std::function<Scene()>& scene_now,
                                   const RunStatus& status) {
  if (verdict_ == WindowVerdict::Quit) return verdict_;
  verdict_ = WindowVerdict::Continue;
  const bool restarted = t < last_t_;
  last_t_ = t;
  last_yaw_ = status.heading * std::numbers::pi / 180;
  double wall = now();
  if (restarted || frames_ == 0) pacer_.anchor(t, wall);

  // After a fall the last state stays on screen until the user restarts or quits.
  const bool hold = status.fell;
  if ((paused_ || hold) && !interrupted()) {
    const Scene scene = scene_now();
    step_once_ = false;
    if (hold) {
      std::fprintf(options_.messages, "fell at t = %s s: %s (r restarts, Ctrl-X quits)\n",
                   shortest_decimal(t).c_str(), status.fall_reason.c_str());
    } else {
      std::fprintf(options_.messages, "paused at t = %s s\n", shortest_decimal(t).c_str());
    }
    std::fflush(options_.messages);
    present(scene, status, false);
    while (((paused_ && !step_once_) || hold) && verdict_ == WindowVerdict::Continue && !interrupted()) {
      WindowEvent event;
      view_changed_ = false;
      while (window_.wait(event, kPausedWait)) {
        handle(event, scene);
        if (verdict_ != WindowVerdict::Continue) break;
      }
      if (view_changed_) present(scene, status, false);
    }
    pacer_.anchor(t, now());
    next_frame_at_ = now() + kFrameInterval;
    if (!paused_ && !hold) {
      std::fprintf(options_.messages, "running from t = %s s\n", shortest_decimal(t).c_str());
      std::fflush(options_.messages);
    }
    return verdict_;
  }

  std::optional<Scene> scene;  // built at most once, and only when needed
  const auto scene_here = [&]() -> const Scene& {
    if (!scene) scene = scene_now();
    return *scene;
  };
  // Until the state is due, events are answered at once: a slow factor leaves long gaps.
  const double due = pacer_.due_at(t);
  for (; wall < due && !paused_ && verdict_ == WindowVerdict::Continue; wall = now()) {
    WindowEvent event;
    if (!window_.wait(event, due - wall)) continue;
    view_changed_ = false;
    handle(event, scene_here());
    if (view_changed_) present(scene_here(), status, false);
  }
  pacer_.note_state(t, wall);
  // Physics first: while the states are late, frames wait (up to
  // kLongestFrameGap), else slow frames would hold the run to one step each.
  const bool late = wall > pacer_.due_at(t) + kLateness;
  if (wall >= next_frame_at_ && (!late || wall - last_frame_at_ >= kLongestFrameGap) &&
      verdict_ == WindowVerdict::Continue) {
    WindowEvent event;
    while (verdict_ == WindowVerdict::Continue && window_.poll(event)) handle(event, scene_here());
    present(scene_here(), status, true);
    next_frame_at_ = std::max(next_frame_at_ + kFrameInterval, wall);
  }
  return verdict_;
}

WindowStats WindowSession::finish() {
  WindowStats stats;
  stats.frames = frames_;
  stats.running_intervals = running_intervals_;
  stats.running_s = running_s_;
  stats.drawing_s = drawing_s_;
  if (frame_writer_) frame_writer_->finish();
  frame_writer_.reset();
  return stats;
}

}  // namespace hopsim
