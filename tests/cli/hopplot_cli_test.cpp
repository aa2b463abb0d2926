// hopplot draws a run's telemetry through gnuplot: one PNG of time series
// (a top view too for a run off the x-z plane) and its script beside it;
// bad logs are refused naming file and line, and nothing is left behind.
#include <gtest/gtest.h>

#include <set>

#include "cli_fixture.hpp"
#include "hopsim/render/png_image.hpp"

namespace hopsim {
namespace {

class HopplotCli : public ProgramCli {
 protected:
  // A short run's telemetry in the test's folder.
  void record(const std::string& args) {
    ASSERT_EQ(run(args + " --duration 3 --quiet --csv run.csv").exit_code, 0);
  }
  // Colours in the figure: a blank or failed plot has one or two.
  static size_t colour_count(const RgbImage& image) {
    std::set<std::uint32_t> colours;
    for (size_t i = 0; i + 2 < image.pixels.size(); i += 3)
      colours.insert(image.pixels[i] << 16 | image.pixels[i + 1] << 8 | image.pixels[i + 2]);
    return colours.size();
  }
};

TEST_F(HopplotCli, DrawsThePanelsOfAPlanarRunAndKeepsItsScript) {
  record("");
  const Result r = run("run.csv", "hopplot");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("wrote run.png and run.gp"), std::string::npos) << r.out;
  const RgbImage figure = read_png((dir_ / "run.png").string());
  EXPECT_EQ(figure.width, 1100);
  EXPECT_EQ(figure.height, 7 * 190) << "seven panels and no top view for a planar run";
  EXPECT_GT(colour_count(figure), 20u) << "curves, labels and their antialiasing";
  const std::string script = slurp(dir_ / "run.gp");
  EXPECT_NE(script.find(fs::absolute(dir_ / "run.csv").string()), std::string::npos) << "the data by its full path";
  EXPECT_NE(script.find("set output \"run.png\""), std::string::npos) << "the script draws the figure it sits beside";
  for (const char* column : {"body_z", "pitch", "roll", "body_vx", "v_des_x", "leg1_angle_y", "slider1_position",
                             "slider1_force", "foot1_ground"})
    EXPECT_NE(script.find(std::string("column(\"") + column + "\")"), std::string::npos) << column;
  EXPECT_EQ(script.find("top view"), std::string::npos);

  // The kept script draws the same figure again.
  fs::remove(dir_ / "run.png");
  ASSERT_EQ(std::system(("cd '" + dir_.string() + "' && gnuplot run.gp").c_str()), 0);
  EXPECT_EQ(read_png((dir_ / "run.png").string()).pixels, figure.pixels);
}

TEST_F(HopplotCli, ARunOffThePlaneGetsItsSidewaysSpeedAndATopView) {
  record("--dim 3 --velocity 0.3 0.4");
  const Result r = run("run.csv -o figure.png", "hopplot");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_png((dir_ / "figure.png").string()).height, 7 * 190 + 560);
  const std::string script = slurp(dir_ / "figure.gp");
  for (const char* column : {"body_vy", "v_des_y", "leg1_angle_x", "body_y"})
    EXPECT_NE(script.find(std::string("column(\"") + column + "\")"), std::string::npos) << column;
  EXPECT_NE(script.find("top view"), std::string::npos);
}

TEST_F(HopplotCli, EveryLegOfTheQuadrupedHasItsCurvesAndItsContactBand) {
  ASSERT_EQ(run("--gait trot --duration 2 --quiet --csv run.csv", "quadruped").exit_code, 0);
  ASSERT_EQ(run("run.csv", "hopplot").exit_code, 0);
  const std::string script = slurp(dir_ / "run.gp");
  for (int leg = 1; leg <= 4; ++leg) {
    const std::string n = std::to_string(leg);
    EXPECT_NE(script.find("column(\"slider" + n + "_force\")"), std::string::npos) << leg;
    EXPECT_NE(script.find("\"foot " + n + "\""), std::string::npos) << leg;
  }
}

TEST_F(HopplotCli, ABadLogIsRefusedNamingFileAndLineAndNothingIsWritten) {
  const auto expect_refused = [&](const std::string& file, const std::string& names) {
    const Result r = run(file, "hopplot");
    EXPECT_EQ(r.exit_code, 2) << file << ": " << r.err;
    EXPECT_NE(r.err.find(names), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "run.png"));
    EXPECT_FALSE(fs::exists(dir_ / "run.gp"));
  };
  expect_refused("missing.csv", "missing.csv: cannot open telemetry log");
  std::ofstream(dir_ / "run.csv") << "t,body_x\n0,0\n";
  expect_refused("run.csv", "run.csv:1: no leg1_angle_y column");
  record("");
  std::string text = slurp(dir_ / "run.csv");
  text.resize(text.size() / 2);  // a row cut short, as a killed run would leave it
  std::ofstream(dir_ / "run.csv", std::ios::binary) << text;
  expect_refused("run.csv", "run.csv:");
  EXPECT_EQ(run("", "hopplot").exit_code, 2) << "the run is required";
}

TEST_F(HopplotCli, WithoutGnuplotItSaysWhatToInstallAndWritesNothing) {
  record("");
  const std::string command = "cd '" + dir_.string() + "' && PATH=/nonexistent '" + test::program("hopplot") +
                              "' run.csv 2> stderr.txt";
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1);
  EXPECT_NE(slurp(dir_ / "stderr.txt").find("gnuplot not found on PATH: plot run.png not written (install gnuplot"),
            std::string::npos)
      << slurp(dir_ / "stderr.txt");
  EXPECT_FALSE(fs::exists(dir_ / "run.png"));
  EXPECT_FALSE(fs::exists(dir_ / "run.gp"));
}

}  // namespace
}  // namespace hopsim
