#include "hopsim/window/window_overlay.hpp"

#include <cstdio>

namespace hopsim {

namespace {

template <typename... Values>
std::string formatted(const char* format, Values... values) {
  char line[160];
  std::snprintf(line, sizeof line, format, values...);
  return line;
}

}  // namespace

std::vector<std::string> overlay_lines(const RunStatus& run, const ViewStatus& view) {
  std::vector<std::string> lines;
  lines.push_back(formatted("t = %.3f s   real time x%.3g (measured x%.2f)   %.0f fps", run.time,
                            view.target_factor, view.achieved_factor, view.frames_per_second));
  if (view.falling_behind && !view.paused)
    lines.push_back(formatted("CANNOT KEEP UP: running at x%.2f of real time, asked x%.3g", view.achieved_factor,
                              view.target_factor));
  if (run.has_motion) {
    std::string motion = formatted("speed %.2f m/s (command %.2f%s)   heading %.1f deg", run.speed,
                                   run.speed_command, run.tracking ? ", tracking" : "", run.heading);
    if (!run.gait.empty()) motion += "   gait " + run.gait;
    lines.push_back(motion);
  }
  std::string modes;
  if (view.paused) modes += "PAUSED (Ctrl-P runs, Ctrl-O steps)   ";
  if (view.writing_frames) modes += "WRITING FRAMES   ";
  modes += view.following ? "camera follows" : "camera fixed";
  lines.push_back(modes + "   h: help");
  if (run.fell) lines.push_back("FELL: " + run.fall_reason);
  return lines;
}

}  // namespace hopsim
