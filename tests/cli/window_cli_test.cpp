// The robot programs' --window under a private Xvfb server, driven with
// xdotool as a user would: keys, mouse drags, screenshots. Each test starts
// its own server (Xvfb picks a free display number and reports it through
// -displayfd), so tests can run side by side. Tests skip when Xvfb, xdotool
// or ImageMagick's import are not installed; CI installs them.
#include <fcntl.h>
#include <sys/stat.h>

#include <algorithm>
#include <cstdlib>
#include <optional>
#include <sstream>

#include "cli_fixture.hpp"
#include "hopsim/io/data_paths.hpp"
#include "hopsim/render/png_image.hpp"

// Last: Xlib's macros (None, Status, ...) would clash with the headers above.
#include <X11/Xlib.h>

namespace hopsim {
namespace {

using namespace std::chrono_literals;

// A screenshot as RGB8 rows, read from the binary PPM ImageMagick writes.
struct Screenshot {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;
  bool operator==(const Screenshot&) const = default;
};

std::optional<Screenshot> read_ppm(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::string magic;
  int max_value = 0;
  Screenshot shot;
  if (!(in >> magic >> shot.width >> shot.height >> max_value) || magic != "P6" || max_value != 255) return {};
  in.get();  // the one whitespace byte before the pixels
  shot.rgb.resize(static_cast<std::size_t>(shot.width) * shot.height * 3);
  if (!in.read(reinterpret_cast<char*>(shot.rgb.data()), static_cast<std::streamsize>(shot.rgb.size()))) return {};
  return shot;
}

// Largest difference of one channel between two images of one size.
int largest_channel_difference(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
  int largest = 0;
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) largest = std::max(largest, std::abs(a[i] - b[i]));
  return largest;
}

class WindowCli : public ProgramCli {
 protected:
  void SetUp() override {
    for (const char* tool : {"Xvfb", "xdotool", "import", "xwininfo"})
      if (!program_on_path(tool)) GTEST_SKIP() << tool << " is not installed";
    ProgramCli::SetUp();
  }

  void TearDown() override {
    if (program_pid_ > 0) {
      ::kill(program_pid_, SIGKILL);
      ::waitpid(program_pid_, nullptr, 0);
    }
    if (xvfb_pid_ > 0) {
      ::kill(xvfb_pid_, SIGTERM);
      ::waitpid(xvfb_pid_, nullptr, 0);
    }
    if (!dir_.empty()) ProgramCli::TearDown();
  }

  // Starts Xvfb with one screen of width x height; returns its display (":N").
  void start_xvfb(int width, int height) {
    int pipe_fds[2];
    ASSERT_EQ(::pipe(pipe_fds), 0);
    std::vector<std::string> args = {"Xvfb", "-displayfd", std::to_string(pipe_fds[1]), "-screen", "0",
                                     std::to_string(width) + "x" + std::to_string(height) + "x24",
                                     "-nolisten", "tcp"};
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addclose(&actions, pipe_fds[0]);
    posix_spawn_file_actions_addopen(&actions, 2, (dir_ / "xvfb.log").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ASSERT_EQ(spawn(args, &actions, environ, xvfb_pid_), 0);
    posix_spawn_file_actions_destroy(&actions);
    ::close(pipe_fds[1]);
    std::string number;
    char c = 0;
    while (::read(pipe_fds[0], &c, 1) == 1 && c != '\n') number += c;
    ::close(pipe_fds[0]);
    ASSERT_FALSE(number.empty()) << "Xvfb did not start: " << slurp(dir_ / "xvfb.log");
    display_ = ":" + number;
  }

  static int spawn(std::vector<std::string> args, posix_spawn_file_actions_t* actions, char** env, pid_t& pid) {
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    return posix_spawnp(&pid, argv[0], actions, nullptr, argv.data(), env);
  }

  // Starts `program args` on the Xvfb display, its output into out.txt and err.txt.
  // With find_window, waits for its window and points the pointer at it.
  void start_program(std::vector<std::string> args, const std::string& program = "monopod",
                     bool find_window = true) {
    args.insert(args.begin(), test::program(program));
    const char* path = std::getenv("PATH");
    std::vector<std::string> env_strings = {"DISPLAY=" + display_, "PATH=" + std::string(path ? path : "/usr/bin:/bin")};
    for (char** e = environ; *e; ++e)
      if (std::string_view(*e).starts_with("LSAN_OPTIONS=") || std::string_view(*e).starts_with("ASAN_OPTIONS="))
        env_strings.push_back(*e);
    std::vector<char*> env;
    for (auto& e : env_strings) env.push_back(e.data());
    env.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, (dir_ / "out.txt").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&actions, 2, (dir_ / "err.txt").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addchdir_np(&actions, dir_.c_str());
    ASSERT_EQ(spawn(args, &actions, env.data(), program_pid_), 0);
    posix_spawn_file_actions_destroy(&actions);
    if (!find_window) return;
    window_id_ = x_command("timeout 60 xdotool search --sync --name '^HopSim " + program + "'");
    ASSERT_FALSE(window_id_.empty()) << slurp(dir_ / "err.txt");
    window_id_ = window_id_.substr(0, window_id_.find('\n'));
    x_command("xdotool mousemove 5 5");  // keys go to the window under the pointer (no window manager)
  }

  // Runs an X client on the display; returns what it printed.
  std::string x_command(const std::string& command) {
    const fs::path out = dir_ / "x_command.txt";
    const std::string line = "DISPLAY=" + display_ + " " + command + " > '" + out.string() + "' 2>&1";
    EXPECT_EQ(std::system(line.c_str()), 0) << command << ": " << slurp(out);
    return slurp(out);
  }

  void key(const std::string& keys) { x_command("xdotool key " + keys); }

  // Waits for the program to exit; its exit code, -1 if it had to be killed.
  int wait_exit(std::chrono::seconds limit = 60s) {
    const auto give_up = std::chrono::steady_clock::now() + limit;
    int status = 0;
    while (std::chrono::steady_clock::now() < give_up) {
      if (::waitpid(program_pid_, &status, WNOHANG) == program_pid_) {
        program_pid_ = 0;
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      }
      std::this_thread::sleep_for(20ms);
    }
    return -1;
  }

  // Waits until the program's output holds a line starting with `prefix`
  // and ending with `suffix`, after the first `skip` such lines; returns what
  // lies between.
  std::string wait_for_line(const std::string& prefix, const std::string& suffix = "", int skip = 0) {
    const auto give_up = std::chrono::steady_clock::now() + 60s;
    while (std::chrono::steady_clock::now() < give_up) {
      int seen = 0;
      for (const std::string& line : lines_of(slurp(dir_ / "out.txt"))) {
        if (line.size() < prefix.size() + suffix.size() || !line.starts_with(prefix) || !line.ends_with(suffix))
          continue;
        if (seen++ == skip) return line.substr(prefix.size(), line.size() - prefix.size() - suffix.size());
      }
      std::this_thread::sleep_for(20ms);
    }
    ADD_FAILURE() << "no line " << prefix << "..." << suffix << " in:\n"
                  << slurp(dir_ / "out.txt") << slurp(dir_ / "err.txt");
    return {};
  }

  // Pauses the running program; the simulated time it paused at.
  double pause() {
    key("ctrl+p");
    return std::stod(wait_for_line("paused at t = ", " s", pauses_++));
  }

  // Lets a paused program run until its simulated time reaches `t`, then
  // pauses it again. Polled by pausing: a fixed wall-time sleep once logged
  // no step at all on a loaded machine.
  void run_on_until(double t) {
    for (double paused_at = -1; paused_at < t && pauses_ < 200;) {
      key("ctrl+p");  // resume
      std::this_thread::sleep_for(100ms);
      paused_at = pause();
    }
  }

  Screenshot screenshot() {
    const fs::path shot = dir_ / "shot.ppm";
    x_command("import -depth 8 -window root ppm:'" + shot.string() + "'");
    std::optional<Screenshot> image = read_ppm(shot);
    EXPECT_TRUE(image.has_value());
    return image.value_or(Screenshot{});
  }

  // Takes screenshots until `wanted` holds (the program draws a key's effect
  // at its next event poll); the last one.
  Screenshot screenshot_until(const std::function<bool(const Screenshot&)>& wanted) {
    const auto give_up = std::chrono::steady_clock::now() + 20s;
    Screenshot shot = screenshot();
    while (!wanted(shot) && std::chrono::steady_clock::now() < give_up) {
      std::this_thread::sleep_for(100ms);
      shot = screenshot();
    }
    return shot;
  }

  static std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
  }

  // One column of a telemetry CSV, by name, row by row (empty when it has none).
  static std::vector<double> column_of(const std::string& csv, const std::string& name) {
    const std::vector<std::string> rows = lines_of(csv);
    if (rows.empty()) return {};
    std::vector<std::string> header;
    for (std::stringstream names(rows[0]); names.good();) header.emplace_back(), std::getline(names, header.back(), ',');
    const size_t column = std::find(header.begin(), header.end(), name) - header.begin();
    if (column == header.size()) return {};
    std::vector<double> values;
    for (size_t i = 1; i < rows.size(); ++i) {
      std::stringstream cells(rows[i]);
      std::string cell;
      for (size_t c = 0; c <= column; ++c) std::getline(cells, cell, ',');
      values.push_back(std::stod(cell));
    }
    return values;
  }

  std::string display_;
  int pauses_ = 0;  // "paused at" lines the program has printed
  std::string window_id_;
  pid_t xvfb_pid_ = 0;
  pid_t program_pid_ = 0;
};

// Asks a window to close as a window manager does when its close button is
// pressed: a WM_PROTOCOLS client message carrying WM_DELETE_WINDOW.
bool send_delete_window(const std::string& display_name, const std::string& window_id) {
  Display* display = XOpenDisplay(display_name.c_str());
  if (display == nullptr) return false;
  const Window window = std::stoul(window_id);
  XEvent event{};
  event.xclient.type = ClientMessage;
  event.xclient.window = window;
  event.xclient.message_type = XInternAtom(display, "WM_PROTOCOLS", False);
  event.xclient.format = 32;
  event.xclient.data.l[0] = static_cast<long>(XInternAtom(display, "WM_DELETE_WINDOW", False));
  event.xclient.data.l[1] = CurrentTime;
  const bool sent = XSendEvent(display, window, False, NoEventMask, &event) != 0;
  XCloseDisplay(display);
  return sent;
}

constexpr double kStep = 0.005;  // s, robots/monopod2d.toml's sim.step

double csv_time(const std::string& row) { return std::stod(row.substr(0, row.find(','))); }

TEST_F(WindowCli, WithoutADisplayExitsTwoNamingItAndWritesNothing) {
  for (const char* display : {"unset", ":7391"}) {
    const std::string env = std::string(display) == "unset" ? "env -u DISPLAY " : "env DISPLAY=:7391 ";
    const std::string command = "cd '" + dir_.string() + "' && " + env + "'" + test::program("monopod") +
                                "' --window --csv out.csv --summary-json out.json > stdout.txt 2> stderr.txt";
    const int status = std::system(command.c_str());
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 2) << display;
    const std::string err = slurp(dir_ / "stderr.txt");
    EXPECT_NE(err.find("--window: cannot open the X display"), std::string::npos) << err;
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
    EXPECT_EQ(slurp(dir_ / "stdout.txt"), "");
    EXPECT_FALSE(fs::exists(dir_ / "out.csv"));
    EXPECT_FALSE(fs::exists(dir_ / "out.json"));
    fs::remove(dir_ / "stdout.txt");
    fs::remove(dir_ / "stderr.txt");
  }
}

// Checked before the display is opened, so these need no X server.
TEST_F(ProgramCli, WindowOptionsAreCheckedBeforeTheDisplay) {
  expect_rejected("--pause", "--pause: only with --window");
  expect_rejected("--realtime-factor 2", "--realtime-factor: only with --window");
  expect_rejected("--window-frames shown", "--window-frames: only with --window");
  expect_rejected("--window --realtime-factor 0", "--realtime-factor 0: must be in [1/64, 64]");
  expect_rejected("--window --realtime-factor nan", "--realtime-factor");
  expect_rejected("--window --realtime-factor 100", "--realtime-factor 100");
  expect_rejected("--window --frames out", "--window: give --frames/--video without --window");
  expect_rejected("--window --size 10x10", "--size 10x10");
}

TEST_F(WindowCli, OpensAtTheRequestedSizeAndCtrlXExitsZero) {
  start_xvfb(640, 480);
  start_program({"--window", "--pause", "--size", "320x200"});
  wait_for_line("paused at t = ", " s");
  const std::string info = x_command("xwininfo -id " + window_id_);
  EXPECT_NE(info.find("Width: 320\n"), std::string::npos) << info;
  EXPECT_NE(info.find("Height: 200\n"), std::string::npos) << info;
  key("ctrl+x");
  EXPECT_EQ(wait_exit(), 0) << slurp(dir_ / "err.txt");
}

TEST_F(WindowCli, CtrlPStopsTimeCtrlOStepsOnceAndCtrlXEndsWithCompleteOutputs) {
  start_xvfb(640, 480);
  start_program({"--window", "--duration", "60", "--csv", "window.csv", "--summary-json", "window.json"});
  std::this_thread::sleep_for(500ms);
  key("ctrl+p");
  const double paused_at = std::stod(wait_for_line("paused at t = ", " s"));
  EXPECT_GT(paused_at, 0);
  std::this_thread::sleep_for(1s);  // paused: simulated time stays
  key("ctrl+o");
  EXPECT_NEAR(std::stod(wait_for_line("paused at t = ", " s", 1)), paused_at + kStep, 1e-9);
  key("ctrl+o");
  const double last = std::stod(wait_for_line("paused at t = ", " s", 2));
  EXPECT_NEAR(last, paused_at + 2 * kStep, 1e-9);
  key("ctrl+x");
  ASSERT_EQ(wait_exit(), 0) << slurp(dir_ / "err.txt");
  // The log ends at the last state shown: a whole run up to then, row by row
  // the same as a run without the window.
  const std::vector<std::string> rows = lines_of(slurp(dir_ / "window.csv"));
  ASSERT_GT(rows.size(), 2u);
  EXPECT_NEAR(csv_time(rows.back()), last, 1e-9);
  EXPECT_EQ(rows.size(), 1 + std::lround(last / kStep) + 1);
  EXPECT_NE(slurp(dir_ / "window.json").find("\"steps\""), std::string::npos);
  EXPECT_NE(slurp(dir_ / "out.txt").find("window: "), std::string::npos);
  Result plain = run("--duration 60 --csv plain.csv");
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  const std::string plain_log = slurp(dir_ / "plain.csv");
  const std::string window_log = slurp(dir_ / "window.csv");
  EXPECT_EQ(plain_log.substr(0, window_log.size()), window_log);
}

TEST_F(WindowCli, ClosingTheWindowEndsTheRunNormally) {
  start_xvfb(640, 480);
  start_program({"--window", "--pause", "--duration", "60", "--csv", "window.csv", "--summary-json", "window.json"});
  wait_for_line("paused at t = ", " s");
  key("ctrl+p");
  wait_for_line("running from t = ", " s");
  std::this_thread::sleep_for(500ms);
  ASSERT_TRUE(send_delete_window(display_, window_id_));
  ASSERT_EQ(wait_exit(), 0) << slurp(dir_ / "err.txt");
  const std::vector<std::string> rows = lines_of(slurp(dir_ / "window.csv"));
  ASSERT_GT(rows.size(), 2u);
  EXPECT_GT(csv_time(rows.back()), 0);
  EXPECT_LT(csv_time(rows.back()), 30);  // ended by the close, not by the duration
  EXPECT_NE(slurp(dir_ / "window.json").find("\"steps\""), std::string::npos);
  EXPECT_NE(slurp(dir_ / "out.txt").find("statistics"), std::string::npos) << "no summary printed";
}

TEST_F(WindowCli, CtrlWWritesTheShownFramesWhileRunning) {
  start_xvfb(320, 240);
  start_program({"--window", "--pause", "--size", "320x240", "--window-frames", "shown"});
  wait_for_line("paused at t = ", " s");
  key("ctrl+w");
  wait_for_line("frames: writing into shown");
  std::this_thread::sleep_for(300ms);
  EXPECT_TRUE(fs::is_empty(dir_ / "shown")) << "frames written while paused";
  key("ctrl+p");
  std::this_thread::sleep_for(1s);
  key("ctrl+w");
  wait_for_line("frames: stopped writing into shown");
  key("ctrl+x");
  ASSERT_EQ(wait_exit(), 0) << slurp(dir_ / "err.txt");
  std::vector<std::string> frames;
  for (const auto& entry : fs::directory_iterator(dir_ / "shown")) frames.push_back(entry.path().filename().string());
  std::sort(frames.begin(), frames.end());
  ASSERT_GT(frames.size(), 10u);  // about 60 a second of wall time
  EXPECT_EQ(frames.front(), "frame_000001.png");
  const RgbImage first = read_png((dir_ / "shown" / frames.front()).string());
  EXPECT_EQ(first.width, 320);
  EXPECT_EQ(first.height, 240);
}

TEST_F(WindowCli, FKeepsTheViewWhereItIsAndStopsFollowing) {
  start_xvfb(320, 240);
  start_program({"--window", "--pause", "--size", "320x240"});
  wait_for_line("paused at t = ", " s");
  key("ctrl+v");
  const std::string following = wait_for_line("Viewpoint = ");
  EXPECT_EQ(wait_for_line("--camera ").find("--camera-fixed"), std::string::npos);
  key("f");
  key("s");  // the thesis programs' key for the same print
  EXPECT_EQ(wait_for_line("Viewpoint = ", "", 1), following);
  EXPECT_NE(wait_for_line("--camera ", "", 1).find(" --camera-fixed"), std::string::npos);
  key("ctrl+x");
  EXPECT_EQ(wait_exit(), 0);
}

TEST_F(WindowCli, ReplaysALogInTheWindow) {
  ASSERT_EQ(run("--duration 1 --csv run.csv").exit_code, 0);
  start_xvfb(640, 480);
  start_program({"--replay", "run.csv", "--window", "--realtime-factor", "2"}, "monopod", false);
  ASSERT_EQ(wait_exit(), 0) << slurp(dir_ / "err.txt");
  const std::string out = slurp(dir_ / "out.txt");
  EXPECT_NE(out.find("window: "), std::string::npos) << out;
}

TEST_F(WindowCli, TelemetryIsTheSameWithAndWithoutTheWindow) {
  start_xvfb(640, 480);
  for (const std::string program : {"monopod", "quadruped"}) {
    start_program({"--window", "--realtime-factor", "4", "--duration", "2", "--csv", "window.csv"}, program, false);
    ASSERT_EQ(wait_exit(), 0) << slurp(dir_ / "err.txt");
    const Result plain = run("--duration 2 --csv plain.csv", program);
    ASSERT_EQ(plain.exit_code, 0) << plain.err;
    const std::string window_log = slurp(dir_ / "window.csv");
    EXPECT_GT(window_log.size(), 1000u);
    EXPECT_TRUE(window_log == slurp(dir_ / "plain.csv")) << program << ": the logs differ";
  }
}

TEST_F(WindowCli, PlusAndMinusChangeTheRealTimeFactor) {
  start_xvfb(320, 240);
  start_program({"--window", "--size", "320x240", "--duration", "600", "--realtime-factor", "0.25"});
  key("plus");
  EXPECT_EQ(wait_for_line("real-time factor "), "0.5");
  key("minus");
  key("minus");
  EXPECT_EQ(wait_for_line("real-time factor ", "", 2), "0.125");
  for (int i = 0; i < 6; ++i) key("plus");
  EXPECT_EQ(wait_for_line("real-time factor ", "", 8), "8");
  const auto since = std::chrono::steady_clock::now();
  std::this_thread::sleep_for(1s);
  key("ctrl+p");
  const double paused_at = std::stod(wait_for_line("paused at t = ", " s"));
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
  // At x8 simulated time runs far ahead of the wall clock (at x1 it would be
  // about 1 s); a loaded machine may lag, hence the loose bound.
  EXPECT_GT(paused_at, 3 * wall) << "wall " << wall << " s";
  key("ctrl+x");
  EXPECT_EQ(wait_exit(), 0);
}

TEST_F(WindowCli, AFallStaysOnScreenUntilRestartOrQuit) {
  // A spin of up to 10 rad/s tips the monopod past 45 degrees at t = 0.14 s.
  start_xvfb(320, 240);
  start_program({"--window", "--size", "320x240", "--perturb-seed", "1", "--perturb-amplitude", "10", "--csv",
                 "window.csv"});
  const std::string fall = wait_for_line("fell at t = ", " (r restarts, Ctrl-X quits)");
  EXPECT_NE(fall.find("|pitch| above 45 deg"), std::string::npos) << fall;
  std::this_thread::sleep_for(500ms);
  EXPECT_EQ(::waitpid(program_pid_, nullptr, WNOHANG), 0) << "the program ended at the fall";
  key("r");
  EXPECT_EQ(wait_for_line("fell at t = ", " (r restarts, Ctrl-X quits)", 1), fall);  // the same run again
  key("ctrl+x");
  ASSERT_EQ(wait_exit(), 0) << slurp(dir_ / "err.txt");
  const std::vector<std::string> rows = lines_of(slurp(dir_ / "window.csv"));
  ASSERT_GT(rows.size(), 2u);
  EXPECT_EQ(csv_time(rows[1]), 0);
  EXPECT_NEAR(csv_time(rows.back()), 0.14, 1e-9);
  EXPECT_NE(slurp(dir_ / "out.txt").find("FELL at 0.140 s"), std::string::npos);
}

TEST_F(WindowCli, RStartsTheRunAgainAtTimeZero) {
  start_xvfb(640, 480);
  start_program({"--window", "--pause", "--duration", "60", "--csv", "window.csv"});
  EXPECT_EQ(wait_for_line("paused at t = ", " s"), "0");
  key("ctrl+p");
  std::this_thread::sleep_for(500ms);
  key("ctrl+p");
  EXPECT_GT(std::stod(wait_for_line("paused at t = ", " s", 1)), 0);
  key("r");
  EXPECT_EQ(wait_for_line("paused at t = ", " s", 2), "0");  // still paused, now at the start
  key("ctrl+x");
  ASSERT_EQ(wait_exit(), 0) << slurp(dir_ / "err.txt");
  const std::vector<std::string> rows = lines_of(slurp(dir_ / "window.csv"));
  ASSERT_EQ(rows.size(), 2u);  // the header and the restarted run's t = 0: the first run's log is gone
  EXPECT_EQ(csv_time(rows[1]), 0);
}

TEST_F(WindowCli, ArrowKeysAndTChangeTheCommandTheRunFollows) {
  start_xvfb(320, 240);
  start_program({"--window", "--size", "320x240", "--duration", "600", "--csv", "window.csv"});
  // The 2D monopod starts at its max_speed, 1.2 m/s.
  key("Down");
  EXPECT_EQ(wait_for_line("speed command ", " m/s"), "1.1");
  key("Down");
  key("Down");
  EXPECT_EQ(wait_for_line("speed command ", " m/s", 2), "0.9");
  key("Left");  // a planar robot has no heading: nothing happens
  const double tracking_from = pause();
  key("t");
  EXPECT_EQ(wait_for_line("tracking "), "on");
  run_on_until(tracking_from + 0.1);
  key("ctrl+x");
  ASSERT_EQ(wait_exit(), 0) << slurp(dir_ / "err.txt");
  EXPECT_EQ(slurp(dir_ / "out.txt").find("heading "), std::string::npos);
  // The log shows the run following each command from the step after its key.
  const std::vector<double> v_des_x = column_of(slurp(dir_ / "window.csv"), "v_des_x");
  ASSERT_GT(v_des_x.size(), 2u);
  std::vector<double> commands;  // v_des_x as it changes
  for (double v : v_des_x)
    if (commands.empty() || v != commands.back()) commands.push_back(v);
  ASSERT_GE(commands.size(), 4u);
  EXPECT_EQ(commands[0], 1.2);
  EXPECT_EQ(commands[1], 1.1);
  const auto at_09 = std::find(commands.begin(), commands.end(), 0.9);
  ASSERT_NE(at_09, commands.end());
  EXPECT_GE(at_09 - commands.begin(), 2);
  // Tracking on: v_des_x becomes the ramped command, from the robot's speed
  // toward 0.9 (in thesis mode it would stay 0.9 to the end).
  EXPECT_NE(at_09 + 1, commands.end());
}

TEST_F(WindowCli, PPushesTheRobotAndTheLogShowsTheForce) {
  start_xvfb(320, 240);
  start_program({"--window", "--size", "320x240", "--duration", "600", "--csv", "window.csv"});
  // The 2D monopod, 13.7 kg: 0.2 N s per kg over 0.1 s, forward.
  const double pushed_from = pause();
  key("p");
  EXPECT_EQ(wait_for_line("push ", " N s forward"), "2.74");
  run_on_until(pushed_from + 0.2);
  key("ctrl+x");
  ASSERT_EQ(wait_exit(), 0) << slurp(dir_ / "err.txt");
  const std::vector<double> force = column_of(slurp(dir_ / "window.csv"), "push_fx");
  const long pushed_steps = std::count_if(force.begin(), force.end(), [](double f) { return std::abs(f - 27.4) < 1e-9; });
  EXPECT_EQ(pushed_steps, 20) << "0.1 s of 5 ms steps at 27.4 N";
  EXPECT_EQ(std::count(force.begin(), force.end(), 0.0) + pushed_steps, static_cast<long>(force.size()));
}

// A log's gait column (gaits() indices) with one switch: `from` until some step, `to` from then on.
void expect_one_switch(const std::vector<double>& gait, double from, double to) {
  ASSERT_FALSE(gait.empty());
  EXPECT_EQ(gait.front(), from);
  EXPECT_EQ(gait.back(), to);
  const auto first_new = std::find(gait.begin(), gait.end(), to);
  EXPECT_TRUE(std::all_of(gait.begin(), first_new, [&](double g) { return g == from; }));
  EXPECT_TRUE(std::all_of(first_new, gait.end(), [&](double g) { return g == to; }));
}

TEST_F(WindowCli, GaitKeysSwitchTheQuadrupedsGaitAndTheLogShowsIt) {
  start_xvfb(320, 240);
  start_program({"--window", "--size", "320x240", "--duration", "600", "--csv", "window.csv"}, "quadruped");
  std::this_thread::sleep_for(500ms);  // a few hops of trot first
  key("3");
  EXPECT_EQ(wait_for_line("gait ", " at the next liftoff"), "bound");
  run_on_until(pause() + 1.0);  // a few strides: the switch comes at the next liftoff
  key("ctrl+x");
  ASSERT_EQ(wait_exit(), 0) << slurp(dir_ / "err.txt");
  expect_one_switch(column_of(slurp(dir_ / "window.csv"), "gait"), 0, 2);  // trot, then bound
}

TEST_F(WindowCli, AGaitKeyBringsTheSpeedKeysToTheNewGaitsLimit) {
  start_xvfb(320, 240);
  // Tracking mode: the trot's limit is 1.5 m/s, the bound's 1.1 (robots/quadruped3d.toml).
  start_program({"--window", "--size", "320x240", "--duration", "600", "--track", "--speed", "1.5"}, "quadruped");
  key("3");
  EXPECT_EQ(wait_for_line("speed command ", " m/s (the bound's limit)"), "1.1");
  key("Up");
  EXPECT_EQ(wait_for_line("speed command ", " m/s"), "1.1") << "the bound's limit holds";
  key("1");
  key("Up");
  EXPECT_EQ(wait_for_line("speed command ", " m/s", 1), "1.2") << "the trot's limit is higher";
  key("ctrl+x");
  EXPECT_EQ(wait_exit(), 0) << slurp(dir_ / "err.txt");
}

TEST_F(WindowCli, KeyFourSwitchesToThePronkAtItsLimit) {
  start_xvfb(320, 240);
  // Tracking at 1.2 m/s: the pronk's tracking limit is 1.3 (robots/quadruped3d.toml), so nothing is lowered;
  // in thesis mode its limit is the file's 1.2 as well.
  start_program({"--window", "--size", "320x240", "--duration", "600", "--track", "--speed", "1.2", "--csv", "window.csv"},
                "quadruped");
  std::this_thread::sleep_for(500ms);  // a few hops of trot first
  key("4");
  EXPECT_EQ(wait_for_line("gait ", " at the next liftoff"), "pronk");
  key("Up");
  EXPECT_EQ(wait_for_line("speed command ", " m/s"), "1.3");
  key("Up");
  EXPECT_EQ(wait_for_line("speed command ", " m/s", 1), "1.3") << "the pronk's limit holds";
  run_on_until(pause() + 1.0);  // a few strides: the switch comes at the next liftoff
  key("ctrl+x");
  ASSERT_EQ(wait_exit(), 0) << slurp(dir_ / "err.txt");
  expect_one_switch(column_of(slurp(dir_ / "window.csv"), "gait"), 0, 3);  // trot, then pronk
}

TEST_F(WindowCli, AGaitKeySaysWhatTheRobotCannotSwitchTo) {
  start_xvfb(320, 240);
  start_program({"--window", "--size", "320x240", "--duration", "600", "--dim", "2"}, "quadruped");
  key("2");
  EXPECT_EQ(wait_for_line("gait pace: this robot does not switch to it (", ")"), "it switches to trot, bound, pronk");
  key("ctrl+x");
  EXPECT_EQ(wait_exit(), 0) << slurp(dir_ / "err.txt");
}

TEST_F(WindowCli, LeftAndRightTurnA3DRobotsHeading) {
  start_xvfb(320, 240);
  start_program({"--window", "--size", "320x240", "--duration", "600"}, "quadruped");
  key("Left");
  EXPECT_EQ(wait_for_line("heading ", " deg"), "15");
  key("Right");
  key("Right");
  EXPECT_EQ(wait_for_line("heading ", " deg", 2), "-15");
  key("ctrl+x");
  EXPECT_EQ(wait_exit(), 0) << slurp(dir_ / "err.txt");
}

TEST_F(WindowCli, CtrlTAndCtrlSChangeThePixels) {
  start_xvfb(320, 240);
  start_program({"--window", "--pause", "--size", "320x240"});
  wait_for_line("paused at t = ", " s");
  key("i");  // no status text: only the scene changes
  std::this_thread::sleep_for(500ms);  // i redraws at the next event poll
  const Screenshot start = screenshot();
  key("ctrl+t");
  const Screenshot plain = screenshot_until([&](const Screenshot& s) { return !(s == start); });
  EXPECT_GT(largest_channel_difference(plain.rgb, start.rgb), 20) << "Ctrl-T changed nothing";
  key("ctrl+t");
  const Screenshot again = screenshot_until([&](const Screenshot& s) { return s == start; });
  EXPECT_TRUE(again == start) << "textures back on should draw the first picture again";
  key("ctrl+s");
  const Screenshot unshadowed = screenshot_until([&](const Screenshot& s) { return !(s == start); });
  EXPECT_GT(largest_channel_difference(unshadowed.rgb, start.rgb), 20) << "Ctrl-S changed nothing";
  key("ctrl+s");
  EXPECT_TRUE(screenshot_until([&](const Screenshot& s) { return s == start; }) == start);
  key("h");
  const Screenshot help = screenshot_until([&](const Screenshot& s) { return !(s == start); });
  EXPECT_GT(largest_channel_difference(help.rgb, start.rgb), 100) << "h showed no help";
  key("ctrl+x");
  EXPECT_EQ(wait_exit(), 0);
}

// The window shows the off-screen renderer's frame unchanged: a paused
// window's screenshot equals --frames' frame of the same state and camera
// BYTE FOR BYTE (a 24-bit TrueColor server stores the 8-bit channels as
// they are). The view is dragged first, and the --camera that Ctrl-V prints
// is what the off-screen run is given.
TEST_F(WindowCli, CtrlVPrintsACameraThatReproducesThePausedWindowExactly) {
  start_xvfb(320, 240);
  start_program({"--window", "--pause", "--size", "320x240"});
  wait_for_line("paused at t = ", " s");
  key("i");
  x_command("xdotool mousemove 100 100 mousedown 1 mousemove 130 110 mousemove 150 90 mouseup 1");
  x_command("xdotool mousemove 150 90 mousedown 3 mousemove 160 120 mouseup 3");
  x_command("xdotool mousemove 5 5");
  key("ctrl+v");
  const std::string viewpoint = "Viewpoint = " + wait_for_line("Viewpoint = ");
  const std::string camera = wait_for_line("--camera ");
  EXPECT_EQ(viewpoint.find("Viewpoint = (0.6,"), std::string::npos) << "the drags did not move the view";
  const Result frames = run("--frames frames --duration 0.02 --fps 50 --size 320x240 --camera " + camera);
  ASSERT_EQ(frames.exit_code, 0) << frames.err;
  const RgbImage frame = read_png((dir_ / "frames" / "frame_000001.png").string());
  const Screenshot shot = screenshot_until([&](const Screenshot& s) { return s.rgb == frame.pixels; });
  ASSERT_EQ(shot.width, 320);
  ASSERT_EQ(shot.height, 240);
  EXPECT_EQ(largest_channel_difference(shot.rgb, frame.pixels), 0) << "camera " << camera;
  EXPECT_TRUE(shot.rgb == frame.pixels);
  key("ctrl+x");
  EXPECT_EQ(wait_exit(), 0);
}

}  // namespace
}  // namespace hopsim
