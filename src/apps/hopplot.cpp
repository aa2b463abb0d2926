// hopplot: a run's telemetry (--csv) as time series in one PNG, through
// gnuplot, the way the thesis shows its runs: body height, pitch and roll,
// speed against its command, hip angles, slider position and force, contact
// phases; a top view of the path for a run that left the x-z plane. The
// script is kept beside the figure (OUT.gp) for restyling.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "hopsim/core/errors.hpp"
#include "hopsim/io/data_paths.hpp"
#include "hopsim/io/gnuplot.hpp"
#include "hopsim/run/telemetry.hpp"
#include "command_line.hpp"

namespace hopsim {
namespace {

namespace fs = std::filesystem;

// What the figure needs to know of a log: its legs and whether it left the x-z plane.
struct LogShape {
  int legs = 0;
  bool left_the_plane = false;  // |body y| or |roll| above 1e-6: a top view is worth drawing
};

LogShape read_log_shape(const std::string& path) {
  std::error_code error;
  if (fs::is_directory(path, error)) throw InputError(path + ": is a directory, not a telemetry log");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open telemetry log");
  std::string header;
  std::getline(in, header);
  LogShape shape;
  std::stringstream names(header);
  for (std::string name; std::getline(names, name, ',');) {
    // "leg<N>_angle_y": one per leg.
    const std::string prefix = "leg", suffix = "_angle_y";
    if (name.size() <= prefix.size() + suffix.size() || name.compare(0, prefix.size(), prefix) != 0 ||
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0)
      continue;
    const std::string number = name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
    if (number.find_first_not_of("0123456789") == std::string::npos && number.size() < 4)
      shape.legs = std::max(shape.legs, std::stoi(number));
  }
  if (shape.legs == 0) throw InputError(path + ":1: no leg1_angle_y column (a log written by --csv is expected)");
  in.clear();
  in.seekg(0);
  // The whole log is checked as replay checks it: every row finite, time increasing.
  parse_telemetry_log(in, path, shape.legs, [&](double, const BodyPoses& poses) {
    if (std::abs(poses.poses[0].position[1]) > 1e-6) shape.left_the_plane = true;
  });
  return shape;
}

std::string column(const std::string& name) { return "(column(" + gnuplot_quote(name) + "))"; }

// One panel: its y label and curves (expression, title) against time.
struct Panel {
  std::string ylabel;
  std::vector<std::pair<std::string, std::string>> curves;
  std::string extra;  // set commands for this panel only
};

std::string plot_script(const std::string& data_path, const std::string& title, const LogShape& shape) {
  const double kDeg = 180 / M_PI;
  const std::string deg = "*" + std::to_string(kDeg);
  std::vector<Panel> panels;
  panels.push_back({"body height (m)", {{column("body_z"), "body z"}}, ""});
  panels.push_back({"attitude (deg)",
                    {{"(column(\"pitch\")" + deg + ")", "pitch"}, {"(column(\"roll\")" + deg + ")", "roll"}},
                    ""});
  Panel speed{"speed (m/s)", {{column("body_vx"), "v_x"}, {column("v_des_x"), "v_x commanded"}}, ""};
  if (shape.left_the_plane) {
    speed.curves.push_back({column("body_vy"), "v_y"});
    speed.curves.push_back({column("v_des_y"), "v_y commanded"});
  }
  panels.push_back(speed);
  Panel hips{"hip angle (deg)", {}, ""}, slider{"slider position (m)", {}, ""}, force{"slider force (N)", {}, ""};
  Panel phases{"contact", {}, ""};
  std::string phase_tics;
  for (int leg = 1; leg <= shape.legs; ++leg) {
    const std::string n = std::to_string(leg);
    hips.curves.push_back({"(column(\"leg" + n + "_angle_y\")" + deg + ")", "leg " + n + " about y"});
    if (shape.left_the_plane)
      hips.curves.push_back({"(column(\"leg" + n + "_angle_x\")" + deg + ")", "leg " + n + " about x"});
    slider.curves.push_back({column("slider" + n + "_position"), "slider " + n});
    force.curves.push_back({column("slider" + n + "_force"), "slider " + n});
    // Each foot's phase as a band of its own: 1 high = on the ground.
    phases.curves.push_back({"(column(\"foot" + n + "_ground\")*0.7 + " + std::to_string(leg - 1) + ")", "foot " + n});
    phase_tics += (leg > 1 ? ", " : "") + gnuplot_quote("foot " + n) + " " + std::to_string(leg - 1) + ".35";
  }
  phases.extra = "set ytics (" + phase_tics + ")\nset yrange [-0.2:" + std::to_string(shape.legs) + "]\n";
  panels.insert(panels.end(), {hips, slider, force, phases});

  std::ostringstream out;
  out << "# Drawn by hopplot from " << data_path << "; run again with: gnuplot THIS_FILE\n"
      << "data = " << gnuplot_quote(data_path) << "\n"
      << "set datafile separator comma\n"
      << "set multiplot title " << gnuplot_quote(title) << "\n";
  const int rows = static_cast<int>(panels.size());
  const double top_view = shape.left_the_plane ? 0.28 : 0.0;  // share of the height for the top view
  const double row_height = (0.95 - top_view) / rows;
  out << "set lmargin 12\nset rmargin 24\nset key outside right top\nset grid\n";
  for (int r = 0; r < rows; ++r) {
    const Panel& p = panels[static_cast<size_t>(r)];
    out << "set size 1," << row_height << "\nset origin 0," << (0.95 - (r + 1) * row_height) << "\n"
        << "set ylabel " << gnuplot_quote(p.ylabel) << "\n"
        << (r + 1 == rows ? "set xlabel \"time (s)\"\n" : "unset xlabel\n") << p.extra << "plot ";
    for (size_t c = 0; c < p.curves.size(); ++c)
      out << (c ? ", \\\n     " : "") << "data using " << column("t") << ":" << p.curves[c].first
          << " with lines title " << gnuplot_quote(p.curves[c].second);
    out << "\n";
    if (!p.extra.empty()) out << "set ytics auto\nset autoscale y\n";
  }
  if (shape.left_the_plane) {
    out << "set size 1," << top_view - 0.02 << "\nset origin 0,0\nset size ratio -1\n"
        << "set xlabel \"x (m)\"\nset ylabel \"y (m)\"\n"
        << "plot data using " << column("body_x") << ":" << column("body_y")
        << " with lines title \"path (top view)\", \\\n"
        << "     data every ::0::0 using " << column("body_x") << ":" << column("body_y")
        << " with points pt 7 title \"start\"\n";
  }
  out << "unset multiplot\n";
  return out.str();
}

int run_main(int argc, char** argv) {
  CLI::App app(
      "Draws a run's telemetry (a robot program's --csv) as time series in one PNG through gnuplot:\n"
      "body height, pitch and roll, speed with its command, hip angles, slider position and force,\n"
      "and each foot's contact phase; for a run that left the x-z plane (3D) also a top view of its\n"
      "path. The gnuplot script is written beside the figure (OUT.gp: restyle it, run gnuplot OUT.gp).",
      "hopplot");
  std::string csv_path, png_path;
  app.add_option("run", csv_path, "telemetry CSV written by --csv")->required();
  app.add_option("-o,--output", png_path, "the PNG to write (default: RUN.png beside RUN.csv)");
  if (auto exit_code = parse_command_line(app, argc, argv, "hopplot")) return *exit_code;
  if (png_path.empty()) png_path = companion_path(csv_path, ".csv", ".png");
  const LogShape shape = read_log_shape(csv_path);
  const std::string terminal = "pngcairo size 1100," + std::to_string(7 * 190 + (shape.left_the_plane ? 560 : 0)) +
                               " font 'sans,9' noenhanced";
  const std::string script =
      plot_script(fs::absolute(csv_path).string(), fs::path(csv_path).filename().string(), shape);
  const std::string warning = write_gnuplot_figure("plot", png_path, terminal, script);
  if (!warning.empty()) {
    std::fprintf(stderr, "hopplot: %s\n", warning.c_str());
    return kExitEnvironment;
  }
  std::printf("hopplot: wrote %s and %s\n", png_path.c_str(), gnuplot_script_path(png_path).c_str());
  return kExitOk;
}

}  // namespace
}  // namespace hopsim

int main(int argc, char** argv) {
  return hopsim::run_reporting_errors("hopplot", [&] { return hopsim::run_main(argc, argv); });
}
