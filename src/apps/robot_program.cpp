#include "robot_program.hpp"

#include <CLI/CLI.hpp>

#include "command_line.hpp"
#include "listings.hpp"

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <numbers>
#include <optional>
#include <sstream>
#include <string_view>
#include <tuple>

#include "hopsim/io/atomic_file.hpp"
#include "hopsim/io/data_paths.hpp"
#include "hopsim/io/number_format.hpp"
#include "hopsim/core/errors.hpp"
#include "hopsim/io/toml_schema.hpp"
#include "hopsim/model/ode_runtime.hpp"
#include "hopsim/render/frame_recorder.hpp"
#include "hopsim/run/robot_registry.hpp"
#include "hopsim/spec/robot_spec.hpp"
#include "hopsim/run/foothold_map.hpp"
#include "hopsim/run/push.hpp"
#include "hopsim/terrain/terrain_file.hpp"
#include "hopsim/run/run.hpp"
#include "hopsim/run/summary.hpp"
#include "hopsim/run/telemetry.hpp"
#include "hopsim/window/window_observer.hpp"
#include "hopsim/window/window_session.hpp"

namespace hopsim {

namespace {

// The one piece of process state: which signal asked the run to stop. A
// signal handler can do nothing else safely; the run loop polls it.
volatile std::sig_atomic_t stop_signal = 0;
extern "C" void request_stop(int signal_number) { stop_signal = signal_number; }

struct Options {
  int dim = 0;
  std::string gait;
  std::string robot_file;
  double duration = 10;
  std::optional<double> speed;
  bool track = false;
  bool adapt_to_ground = false;
  std::optional<double> heading_deg, turn_rate_deg_s;
  std::string commands_path;
  std::vector<double> velocity;
  std::vector<double> target;
  std::vector<std::string> waypoints;  // "X,Y" each
  std::vector<std::string> pushes;     // "AT_S,FX,FY,FZ,DURATION_S" each
  std::string terrain_path;
  bool plan_footholds = false;
  std::vector<std::string> sets;
  std::string csv_path;
  std::string summary_json_path;
  std::optional<long long> perturb_seed;
  double perturb_amplitude = 0.01;
  bool list_columns = false;
  bool list_keys = false;
  bool json = false;
  bool quiet = false;
  // Rendering
  std::string frames_dir;
  std::string video_path;
  double fps = 30;
  std::string size = "640x480";
  bool overwrite = false;
  bool no_textures = false;
  bool no_shadows = false;
  std::vector<double> camera;  // X,Y,Z,H,P,R
  bool camera_fixed = false;
  std::string replay_path;
  // The interactive window
  bool window = false;
  std::optional<double> realtime_factor;  // default 1
  bool pause = false;
  std::optional<std::string> window_frames;  // default window_frames
};

// The spec's registered robot at these poses, on its ground (null: the plane).
Scene robot_on_ground(const RobotSpec& spec, const BodyPoses& poses, double t,
                      const std::shared_ptr<const HeightGrid>& ground) {
  Scene scene = registered_robot(spec.kind).scene(spec, poses, t);
  scene.ground = ground;
  return scene;
}

// Renders the states a run (or a log) offers as frames at the chosen rate.
class FrameObserver final : public StepObserver {
 public:
  // ground: the terrain's heights (null: the plane).
  FrameObserver(const RobotSpec& spec, FrameRecorder& recorder, std::shared_ptr<const HeightGrid> ground)
      : spec_(spec), recorder_(recorder), ground_(std::move(ground)) {}
  void on_step(const Simulation& sim) override { offer(sim.time(), sim.poses()); }
  void offer(double t, const BodyPoses& poses) {
    while (recorder_.due(t, spec_.sim.step)) recorder_.record(robot_on_ground(spec_, poses, t, ground_));
  }

 private:
  const RobotSpec& spec_;
  FrameRecorder& recorder_;
  std::shared_ptr<const HeightGrid> ground_;
};

// Two observers in one pass per step.
class BothObservers final : public StepObserver {
 public:
  BothObservers(StepObserver* first, StepObserver* second) : first_(first), second_(second) {}
  void on_step(const Simulation& sim) override {
    if (first_) first_->on_step(sim);
    if (second_) second_->on_step(sim);
  }

 private:
  StepObserver* first_;
  StepObserver* second_;
};

std::string join(const std::vector<std::string>& values) {
  std::string out;
  for (const auto& v : values) out += (out.empty() ? "" : "|") + v;
  return out;
}

std::string show(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

// "X,Y" as two finite numbers, nothing else.
std::optional<Vec2> parse_point(const std::string& text) {
  const size_t comma = text.find(',');
  if (comma == std::string::npos) return std::nullopt;
  const std::optional<double> x = parse_finite_decimal(std::string_view(text).substr(0, comma)),
                              y = parse_finite_decimal(std::string_view(text).substr(comma + 1));
  if (!x || !y) return std::nullopt;
  return Vec2(*x, *y);
}

MotionCommand motion_command(const Options& o, const RobotSpec& spec) {
  MotionCommand command;
  const double v_max = spec.controller.speed_limit();
  auto check_speed = [&](const char* option, double v) {
    if (!std::isfinite(v) || std::abs(v) > v_max)
      throw InputError(std::string(option) + " " + show(v) + ": must be within [-" + show(v_max) + ", " + show(v_max) +
                       "] m/s (" + spec.controller.speed_limit_key() + " of " + spec.source + ")");
  };
  const double turn_limit = spec.controller.turn_rate_limit_deg_s;
  for (const auto& [option, value, limit] : {std::tuple{"--heading", o.heading_deg, 360.0},
                                             std::tuple{"--turn-rate", o.turn_rate_deg_s, turn_limit}}) {
    if (!value) continue;
    if (spec.dim != 3) throw InputError(std::string(option) + ": only for 3D robots");
    if (!o.target.empty()) throw InputError(std::string(option) + ": not with --target (a target sets the direction)");
    if (!o.waypoints.empty()) throw InputError(std::string(option) + ": not with --waypoint (a path sets the direction)");
    if (!std::isfinite(*value) || std::abs(*value) > limit)
      throw InputError(std::string(option) + " " + show(*value) + ": must be within [-" + show(limit) + ", " +
                       show(limit) + "] " +
                       (limit == 360.0 ? "deg" : "deg/s (controller.turn_rate_limit_deg_s of " + spec.source + ")"));
  }
  command.heading = o.heading_deg.value_or(0) * std::numbers::pi / 180;
  command.turn_rate = o.turn_rate_deg_s.value_or(0) * std::numbers::pi / 180;
  if (!o.waypoints.empty()) {
    if (spec.dim != 3) throw InputError("--waypoint: only for 3D robots");
    if (!o.target.empty()) throw InputError("--waypoint: not with --target (a target is a path of one point)");
    if (!o.velocity.empty()) throw InputError("--waypoint: not with --velocity (give the path's speed with --speed)");
    command.mode = MotionCommand::Mode::Path;
    for (const std::string& text : o.waypoints) {
      const std::optional<Vec2> point = parse_point(text);
      if (!point) throw InputError("--waypoint " + text + ": expected X,Y in m (two finite numbers)");
      command.waypoints.push_back(*point);
    }
    command.path_speed = o.speed.value_or(spec.controller.default_speed());
    if (!std::isfinite(command.path_speed) || command.path_speed < 0 || command.path_speed > v_max)
      throw InputError("--speed " + show(command.path_speed) + ": a path's speed must be within [0, " + show(v_max) +
                       "] m/s (" + spec.controller.speed_limit_key() + " of " + spec.source + ")");
    return command;
  }
  if (!o.target.empty()) {
    if (o.speed || !o.velocity.empty()) throw InputError("--target: give either --target or --speed/--velocity, not both");
    if (o.target.size() != 2 || !std::isfinite(o.target[0]) || !std::isfinite(o.target[1]))
      throw InputError("--target: expected X,Y in m (two finite numbers)");
    command.mode = MotionCommand::Mode::Target;
    command.target = {o.target[0], o.target[1]};
    return command;
  }
  if (!o.velocity.empty()) {
    if (spec.dim != 3) throw InputError("--velocity: only for 3D robots (use --speed in 2D)");
    if (o.speed) throw InputError("--velocity: give either --speed or --velocity, not both");
    if (o.velocity.size() != 2) throw InputError("--velocity: expected VX,VY in m/s");
    check_speed("--velocity", o.velocity[0]);
    check_speed("--velocity", o.velocity[1]);
    command.velocity = {o.velocity[0], o.velocity[1]};
    return command;
  }
  double speed = o.speed.value_or(spec.controller.default_speed());
  check_speed("--speed", speed);
  command.velocity = {speed, 0};
  return command;
}

FrameRecorderOptions frame_options(const Options& o, const RobotSpec& spec) {
  FrameRecorderOptions f;
  f.frames_dir = o.frames_dir;
  f.video_path = o.video_path;
  f.fps = o.fps;
  std::tie(f.width, f.height) = FrameRecorder::parse_size(o.size, "--size");
  f.overwrite = o.overwrite;
  f.textures = !o.no_textures;
  f.shadows = !o.no_shadows;
  f.textures_dir = textures_directory();
  f.duration = o.duration;
  f.camera.xyz = spec.render.camera_offset;
  f.camera.hpr = spec.render.camera_hpr;
  if (!o.camera.empty()) {
    if (o.camera.size() != 6) throw InputError("--camera: expected X,Y,Z,H,P,R (m and degrees)");
    for (double v : o.camera)
      if (!std::isfinite(v)) throw InputError("--camera: values must be finite");
    // Given in world coordinates at the start; a following camera keeps that offset.
    for (int i = 0; i < 3; ++i) f.camera.xyz[i] = o.camera[i] - (o.camera_fixed ? 0 : spec.body.position[i]);
    f.camera.hpr = {o.camera[3], o.camera[4], o.camera[5]};
  } else if (o.camera_fixed) {
    for (int i = 0; i < 3; ++i) f.camera.xyz[i] += spec.body.position[i];
  }
  f.camera.follow = !o.camera_fixed;
  if (!std::isfinite(o.fps) || o.fps <= 0 || o.fps > 1000)
    throw InputError("--fps " + show(o.fps) + ": must be in (0, 1000] frames per simulated second");
  return f;
}

void print_window_stats(const RobotEntry& program, const WindowStats& stats) {
  std::printf("%s: window: %ld frames shown, %.1f frames/s while running; drawing and copying one took %.2f ms (%.0f/s)\n",
              program.kind.name.c_str(), stats.frames, stats.frames_per_second(),
              stats.frames > 0 ? 1e3 * stats.drawing_s / stats.frames : 0.0, stats.drawable_per_second());
}

// --window and the options that only it takes, checked before anything opens.
void check_window_options(const Options& o, const FrameRecorderOptions& frames) {
  if (!o.window) {
    if (o.realtime_factor) throw InputError("--realtime-factor: only with --window");
    if (o.pause) throw InputError("--pause: only with --window");
    if (o.window_frames) throw InputError("--window-frames: only with --window");
    return;
  }
  if (frames.records())
    throw InputError("--window: give --frames/--video without --window (in the window Ctrl-W writes frames)");
  const double factor = o.realtime_factor.value_or(1);
  if (!std::isfinite(factor) || factor < 1.0 / 64 || factor > 64)
    throw InputError("--realtime-factor " + show(factor) + ": must be in [1/64, 64] simulated s per wall s");
  if (o.window_frames && o.window_frames->empty()) throw InputError("--window-frames: expected a directory");
}

WindowOptions window_options(const RobotEntry& program, const Options& o, const RobotSpec& spec,
                             const FrameRecorderOptions& frames, const MotionCommand& command) {
  WindowOptions w;
  w.command = command;
  const auto limits_of = [&](const ControllerSpec& controller) {
    return CommandLimits{controller.max_speed, controller.track_max_speed, spec.controller.track, spec.dim == 3};
  };
  w.command_limits = limits_of(spec.controller);
  w.robot_mass = spec.total_mass();
  for (const auto& [gait, controller] : spec.gait_controllers) w.switchable_gaits.emplace_back(gait, limits_of(controller));
  w.dim = spec.dim;
  w.title = "HopSim " + program.kind.name + (o.replay_path.empty() ? "" : " (replay of " + o.replay_path + ")");
  w.render.width = frames.width;
  w.render.height = frames.height;
  w.render.textures = frames.textures;
  w.render.shadows = frames.shadows;
  w.render.textures_dir = frames.textures_dir;
  w.camera = frames.camera;
  w.camera_origin = spec.body.position;  // --camera is given in world coordinates at the start
  w.realtime_factor = o.realtime_factor.value_or(1);
  w.start_paused = o.pause;
  if (o.window_frames) w.frames_dir = *o.window_frames;
  w.interrupt = &stop_signal;
  return w;
}

void add_frame_stats(Summary& summary, const FrameStats& stats) {
  summary.set("frames", static_cast<long>(stats.frames));
  summary.set("render_s", stats.render_s);
  summary.set("encode_s", stats.encode_s);
}

std::ifstream open_replay_log(const std::string& path) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) throw InputError("--replay " + path + ": is a directory, not a telemetry log");
  std::ifstream log(path, std::ios::binary);
  if (!log) throw InputError("--replay " + path + ": cannot open telemetry log");
  return log;
}

// Reads the whole log once before anything is drawn or created, so a
// malformed row late in the file leaves nothing behind.
void check_replay_log(const std::string& path, const RobotSpec& spec) {
  std::ifstream log = open_replay_log(path);
  parse_telemetry_log(log, path, spec.leg_count(), [](double, const BodyPoses&) {});
}

// Frames from a telemetry log, no physics: the same scenes the live run drew.
int replay(const RobotEntry& program, const Options& o, const RobotSpec& spec, FrameRecorderOptions frames,
           WindowSession* window, const std::shared_ptr<const Terrain>& terrain) {
  std::unique_ptr<FrameRecorder> recorder;
  const std::shared_ptr<const HeightGrid> ground = terrain ? terrain->grid() : nullptr;
  if (frames.records()) recorder = std::make_unique<FrameRecorder>(frames);
  std::unique_ptr<FrameObserver> observer;
  if (recorder) observer = std::make_unique<FrameObserver>(spec, *recorder, ground);
  long rows = 0;
  WindowVerdict verdict = WindowVerdict::Restart;
  while (verdict == WindowVerdict::Restart) {  // r in the window reads the log again from its start
    verdict = WindowVerdict::Continue;
    std::ifstream log = open_replay_log(o.replay_path);
    rows = parse_telemetry_log(log, o.replay_path, spec.leg_count(), [&](double t, const BodyPoses& poses) {
      if (stop_signal || verdict != WindowVerdict::Continue) return;
      if (observer) observer->offer(t, poses);
      if (window) {
        RunStatus status;
        status.time = t;
        verdict = window->offer(t, [&] { return robot_on_ground(spec, poses, t, ground); }, status);
      }
    });
  }
  std::optional<FrameStats> stats;
  if (recorder) stats = recorder->finish();
  std::optional<WindowStats> window_stats;
  if (window) window_stats = window->finish();
  if (stop_signal) return 128 + stop_signal;
  if (!o.quiet && stats)
    std::printf("%s: replayed %s: %ld rows, %d frames, render %.3f s, encode %.3f s\n", program.kind.name.c_str(),
                o.replay_path.c_str(), rows, stats->frames, stats->render_s, stats->encode_s);
  if (!o.quiet && window_stats) print_window_stats(program, *window_stats);
  return kExitOk;
}

// --list-keys and --list-columns: what the loaded robot's file holds and its telemetry logs.
int print_listing(const Options& o, const RobotSpec& spec) {
  if (o.list_keys && o.list_columns) throw InputError("--list-keys: give either --list-keys or --list-columns, not both");
  const std::vector<KeyRule> keys = robot_key_rules(registered_robot(spec.kind).kind, robot_kinds());
  const std::vector<TelemetryColumn> columns = telemetry_columns(spec.leg_count());
  const std::string text = o.list_keys ? (o.json ? key_listing_json(spec.name, spec.kind, keys) : key_listing(keys))
                                       : (o.json ? column_listing_json(columns) : column_listing(columns));
  std::fputs(text.c_str(), stdout);
  return kExitOk;
}

int run(const RobotEntry& program, const Options& o) {
  const std::string robot_path =
      o.robot_file.empty() ? robot_file_path(default_robot_file(program, o.dim)) : o.robot_file;
  std::vector<Override> overrides;
  for (const auto& s : o.sets) overrides.push_back(parse_override(s));
  if (o.track) overrides.push_back({"controller.track", "true"});
  if (o.adapt_to_ground) overrides.push_back({"controller.adapt_to_ground", "true"});
  const RobotSpec spec = load_robot(robot_path, overrides, o.gait);
  if (spec.dim != o.dim && o.robot_file.empty())
    throw InputError(robot_path + ": robot.dim is " + std::to_string(spec.dim) + " but --dim is " + std::to_string(o.dim));
  if (o.json && !o.list_keys && !o.list_columns) throw InputError("--json: give it with --list-keys or --list-columns");
  if (o.list_keys || o.list_columns) return print_listing(o, spec);
  if (!std::isfinite(o.duration) || o.duration <= 0 || o.duration > 1e6)
    throw InputError("--duration " + show(o.duration) + ": must be in (0, 1e6] s");
  if (!std::isfinite(o.perturb_amplitude) || o.perturb_amplitude < 0 || o.perturb_amplitude > 10)
    throw InputError("--perturb-amplitude " + show(o.perturb_amplitude) + ": must be in [0, 10] rad/s");
  if (o.perturb_seed && *o.perturb_seed < 0)
    throw InputError("--perturb-seed " + std::to_string(*o.perturb_seed) + ": must be a whole number >= 0");
  const MotionCommand command = motion_command(o, spec);
  const CommandSchedule schedule = o.commands_path.empty() ? CommandSchedule{} : load_command_schedule(o.commands_path, spec);
  std::vector<Push> pushes;
  for (const std::string& text : o.pushes) pushes.push_back(parse_push_option(text, spec.dim));
  std::shared_ptr<const Terrain> terrain;
  if (!o.terrain_path.empty()) {
    terrain = std::make_shared<const Terrain>(load_terrain(o.terrain_path), spec.dim);
    check_terrain_start(*terrain, spec);
  }
  if (o.plan_footholds) {
    if (!terrain) throw InputError("--plan-footholds: give --terrain (the footholds are planned on it)");
    // Whether this robot can, asked of a controller that runs nothing.
    make_controller(spec, command, program.kind.gaits.empty() ? "" : o.gait)
        ->plan_footholds(foothold_map(*terrain, spec.controller.foothold_margin));
  }
  const FrameRecorderOptions frames = frame_options(o, spec);
  check_window_options(o, frames);
  if (!o.replay_path.empty() && !frames.records() && !o.window)
    throw InputError("--replay: give --frames DIR and/or --video FILE.mp4 to render the log into, or --window");
  if (!o.replay_path.empty() && !o.commands_path.empty())
    throw InputError("--commands: not with --replay (a replay runs no physics)");
  if (!o.replay_path.empty() && !o.pushes.empty()) throw InputError("--push: not with --replay (a replay runs no physics)");
  if (!o.replay_path.empty()) check_replay_log(o.replay_path, spec);
  if (frames.records()) FrameRecorder::validate(frames);  // may create the frames directory: inputs are valid
  // Opened before any output exists: without a display nothing is left behind.
  std::unique_ptr<WindowSession> window;
  if (o.window) window = std::make_unique<WindowSession>(window_options(program, o, spec, frames, command));
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  if (!o.replay_path.empty()) return replay(program, o, spec, frames, window.get(), terrain);

  RunRequest request;
  request.command = command;
  request.schedule = schedule;
  request.pushes = pushes;
  if (o.perturb_seed) request.initial = perturbed_start(spec.dim, static_cast<std::uint64_t>(*o.perturb_seed), o.perturb_amplitude);
  if (!program.kind.gaits.empty()) request.gait = o.gait;
  request.duration_s = o.duration;
  request.terrain = terrain;
  request.plan_footholds = o.plan_footholds;

  // Inputs are valid: only now create outputs. The window only watches the
  // run (after the telemetry has seen each step); r in it starts the run and
  // its log afresh.
  std::unique_ptr<AtomicOutputFile> csv;
  std::unique_ptr<TelemetryWriter> telemetry;
  std::unique_ptr<FrameRecorder> recorder;
  std::unique_ptr<FrameObserver> frame_observer;
  if (frames.records()) {
    recorder = std::make_unique<FrameRecorder>(frames);
    frame_observer = std::make_unique<FrameObserver>(spec, *recorder, terrain ? terrain->grid() : nullptr);
  }
  RunOutcome outcome;
  WindowVerdict verdict = WindowVerdict::Restart;
  while (verdict == WindowVerdict::Restart) {
    telemetry.reset();
    csv.reset();  // a restarted run's log replaces the abandoned one
    if (!o.csv_path.empty()) {
      csv = std::make_unique<AtomicOutputFile>(o.csv_path);
      telemetry = std::make_unique<TelemetryWriter>(csv->stream(), spec.leg_count());
    }
    std::unique_ptr<WindowObserver> window_observer;
    if (window) window_observer = std::make_unique<WindowObserver>(*window, spec);
    BothObservers observers(telemetry.get(), window_observer ? static_cast<StepObserver*>(window_observer.get())
                                                             : frame_observer.get());
    outcome = run_simulation(
        spec, request, &observers,
        [&] { return stop_signal != 0 || (window_observer && window_observer->stop_requested()); },
        [&] { return window ? window->take_command() : std::nullopt; },
        [&] { return window ? window->take_push() : std::nullopt; },
        [&] { return window ? window->take_gait() : std::nullopt; });
    verdict = window_observer && !stop_signal ? window_observer->verdict() : WindowVerdict::Continue;
    if (verdict == WindowVerdict::Quit) outcome.interrupted = false;  // the user ended the run: outputs complete
  }
  std::optional<FrameStats> frame_stats;
  if (recorder) frame_stats = recorder->finish();  // every queued frame written whole, even when interrupted
  std::optional<WindowStats> window_stats;
  if (window) window_stats = window->finish();
  if (outcome.interrupted) {
    if (csv) csv->commit_partial();  // every row written so far is whole
    std::fprintf(stderr, "%s: interrupted at t = %.3f s; outputs closed\n", program.kind.name.c_str(),
                 outcome.simulated_s);
    return 128 + stop_signal;
  }
  Summary& summary = outcome.summary;
  if (o.perturb_seed) summary.set("perturb_seed", static_cast<long>(*o.perturb_seed));
  if (frame_stats) add_frame_stats(summary, *frame_stats);

  if (csv) csv->commit();
  if (!o.summary_json_path.empty()) write_file_atomically(o.summary_json_path, summary_json(summary));
  if (!o.quiet) std::fputs(summary_text(summary).c_str(), stdout);
  if (!o.quiet && window_stats) print_window_stats(program, *window_stats);
  return kExitOk;
}

}  // namespace

int run_robot_program(const std::string& name, int argc, char** argv) {
  const RobotEntry* found = nullptr;
  try {
    found = &registered_robot(name);
  } catch (const InputError& e) {  // a program built for a robot.kind with no registry row
    std::fprintf(stderr, "%s: internal error: %s\n", name.c_str(), e.what());
    return kExitEnvironment;
  }
  const RobotEntry& program = *found;
  const RobotKind& kind = program.kind;
  CLI::App app(program.description, kind.name);
  app.get_formatter()->column_width(34);
  Options o;
  o.dim = kind.dims.front();
  if (!kind.gaits.empty()) o.gait = kind.gaits.front();

  if (kind.dims.size() > 1)
    app.add_option("--dim", o.dim, "2 (planar) or 3 (default " + std::to_string(o.dim) + ")")
        ->check(CLI::IsMember(kind.dims));
  if (!kind.gaits.empty())
    app.add_option("--gait", o.gait, join(kind.gaits) + " (default " + o.gait + ")" + program.gait_note)
        ->check(CLI::IsMember(kind.gaits));
  app.add_option("--robot", o.robot_file, "robot file (default robots/" + default_robot_file(program, o.dim) +
                                              " for the chosen --dim" + std::string(kind.gaits.empty() ? "" : "/--gait") + ")");
  app.add_option("--duration", o.duration, "simulated seconds (default 10)");
  app.add_option("--speed", o.speed, "forward speed command in m/s (default: the file's controller.max_speed; with --track at most its track_max_speed)");
  app.add_option("--velocity", o.velocity, "3D only: velocity command VX,VY in m/s")->delimiter(',')->expected(2);
  app.add_flag("--track", o.track,
               "tracking mode: a speed loop makes the achieved speed the command (sets controller.track; "
               "the speed limit becomes controller.track_max_speed)");
  app.add_option("--heading", o.heading_deg,
                 "3D: direction of travel in degrees from +x (the speed or velocity is given along it; "
                 "the quadruped turns its body to it)");
  app.add_option("--turn-rate", o.turn_rate_deg_s,
                 "3D: the heading turns at this many degrees per second (at most the file's controller.turn_rate_limit_deg_s)");
  app.add_option("--commands", o.commands_path,
                 "timed commands FILE.toml: [[command]] tables with at_s and speed, velocity = [vx, vy] or "
                 "waypoints = [[x, y], ...]; 3D: heading_deg, turn_rate_deg_s; track (the command options run until the first)");
  app.add_option("--target", o.target, "run to the point X,Y (m) instead of at a speed")->delimiter(',')->expected(2);
  app.add_option("--waypoint", o.waypoints,
                 "3D: run through the point X,Y (m) at --speed; repeat for a path in order; the robot stops on the last")
      ->take_all();
  app.add_option("--push", o.pushes,
                 "push the body: AT_S,FX,FY,FZ,DURATION_S (s, N world frame, s; repeatable; 2D: FY = 0)")
      ->take_all();
  app.add_option("--terrain", o.terrain_path,
                 "run on this ground instead of the flat plane: FILE.toml with [[step]], [[slope]], [[gap]], "
                 "[[stairs]], [rough] (metres and degrees); the robot is blind to it unless --plan-footholds");
  if (kind.key_groups & static_cast<KeyGroups>(KeyGroup::AlternatingLegs))
    app.add_flag("--adapt-to-ground", o.adapt_to_ground,
                 "blind adaptation to uneven ground: a servo keeps the liftoff speed and (quadruped) the body "
                 "stands parallel to its last footholds (sets controller.adapt_to_ground; controller.liftoff_speed_gain "
                 "and each gait's level_to_footholds say which)");
  app.add_flag("--plan-footholds", o.plan_footholds,
               "with --terrain: the robot is told the terrain and chooses its speed (the biped also each stance's "
               "push) hop by hop so that its feet land clear of gaps and step edges (controller.foothold_*; the 2D "
               "monopod and the biped)");
  app.add_option("--set", o.sets, "override a robot-file key, KEY=VALUE (repeatable), e.g. controller.ks=2600")
      ->take_all();
  app.add_option("--csv", o.csv_path, "write per-step telemetry to this CSV file (columns: --list-columns)");
  app.add_option("--summary-json", o.summary_json_path, "write the run summary as JSON to this file");
  app.add_option("--perturb-seed", o.perturb_seed,
                 "perturb the initial body rates with this seed (2D: pitch rate only)");
  app.add_option("--perturb-amplitude", o.perturb_amplitude, "perturbation amplitude in rad/s (default 0.01)");
  app.add_option("--frames", o.frames_dir, "render PNG frames DIR/frame_000001.png... (DIR is created; see --overwrite)");
  app.add_option("--video", o.video_path, "encode an MP4 through ffmpeg (FILE.mp4)");
  app.add_option("--fps", o.fps, "frames per simulated second (default 30; frame i shows t = i/fps)");
  app.add_option("--size", o.size, "frame size WxH in pixels (default 640x480)");
  app.add_flag("--overwrite", o.overwrite, "allow --frames into a non-empty directory");
  app.add_flag("--no-textures", o.no_textures, "plain ground and sky, as drawstuff's -notex");
  app.add_flag("--no-shadows", o.no_shadows, "no shadows, as drawstuff's -noshadows");
  app.add_option("--camera", o.camera, "viewpoint X,Y,Z,H,P,R (m, degrees; drawstuff convention) at the start")
      ->delimiter(',')->expected(6);
  app.add_flag("--camera-fixed", o.camera_fixed, "keep the camera still instead of following the robot");
  app.add_option("--replay", o.replay_path,
                 "render frames from a telemetry CSV written by --csv, without running physics");
  app.add_flag("--window", o.window,
               "show the run (or --replay) in an X11 window on $DISPLAY, in real time; h in it lists the keys");
  app.add_option("--realtime-factor", o.realtime_factor,
                 "with --window: simulated seconds per wall second (default 1; + and - in the window)");
  app.add_flag("--pause", o.pause, "with --window: start paused (Ctrl-P runs, Ctrl-O steps)");
  app.add_option("--window-frames", o.window_frames,
                 "with --window: where Ctrl-W writes PNG frames (default window_frames; new or empty)");
  app.add_flag("--list-columns", o.list_columns, "print the telemetry columns (name, unit, meaning) and exit");
  app.add_flag("--list-keys", o.list_keys, "print every robot-file key (unit, allowed values, meaning) and exit");
  app.add_flag("--json", o.json, "with --list-keys or --list-columns: print it as JSON");
  app.add_flag("--quiet", o.quiet, "print no summary");
  app.footer(
      "Exit codes: 0 the run completed (fallen or not), 1 the environment failed (e.g. an output "
      "cannot be written), 2 bad input, 130/143 interrupted by SIGINT/SIGTERM.");
  if (auto exit_code = parse_command_line(app, argc, argv, kind.name)) return *exit_code;
  try {
    return run(program, o);
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s: %s\n", kind.name.c_str(), e.what());
    return kExitInput;
  } catch (const EnvironmentError& e) {
    std::fprintf(stderr, "%s: %s\n", kind.name.c_str(), e.what());
    return kExitEnvironment;
  } catch (const OdeError& e) {  // while building the robot; in a step it is a fall
    std::fprintf(stderr, "%s: ODE cannot build this robot: %s\n", kind.name.c_str(), e.what());
    return kExitEnvironment;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: internal error: %s\n", kind.name.c_str(), e.what());
    return kExitEnvironment;
  }
}

}  // namespace hopsim
