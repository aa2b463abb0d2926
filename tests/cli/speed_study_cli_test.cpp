// A speed study as a user runs it: hopsweep on a small thesis-vs-tracking
// grid writes achieved speeds near the commands in tracking mode, the
// thesis's shortfall without it, and the commanded-vs-achieved plot.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>

#include "cli_fixture.hpp"
#include "hopsim/study/study_csv.hpp"

namespace hopsim {
namespace {

class SpeedStudyCli : public ProgramCli {};

TEST_F(SpeedStudyCli, TrackingModeRunsTheCommandedSpeedsAndTheThesisLawsFallShort) {
  std::ofstream(dir_ / "speeds.toml") << "[study]\nprogram = \"monopod\"\ndim = 2\nduration_s = 20.0\nperturb = 3\n"
                                         "[grid]\ncontroller.track = [false, true]\ncommand.speed = [0.3, 0.6]\n";
  const Result result = run("speeds.toml --out speeds.csv --jobs 2 --quiet", "hopsweep");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const CsvTable csv = read_csv((dir_ / "speeds.csv").string());
  auto column = [&](const std::string& name) {
    const auto it = std::find(csv.header.begin(), csv.header.end(), name);
    EXPECT_NE(it, csv.header.end()) << name;
    return static_cast<size_t>(it - csv.header.begin());
  };
  const size_t track = column("controller.track"), speed = column("command.speed");
  const size_t achieved = column("achieved_speed_mps_mean"), falls = column("falls");
  ASSERT_EQ(csv.rows.size(), 4u);
  for (const CsvRow& row : csv.rows) {
    const double command = std::atof(row[speed].c_str());
    const double mean = std::atof(row[achieved].c_str());
    SCOPED_TRACE(row[0]);
    EXPECT_EQ(row[falls], "0");
    if (row[track] == "true") {
      // Measured, 20 s runs, seeds 1-3: 0.3000 at 0.3 and 0.6002 at 0.6 (20 seeds: 0.3001 and 0.5999,
      // the ensemble's std at most 0.0013); 10 s runs settled less before the monopod's tracking gains
      // (0.592 at 0.6; now 0.599), so 20 s. 0.01 m/s is several times the worst seen: room for another
      // compiler's rounding, not for a loop that stops tracking.
      EXPECT_NEAR(mean, command, 0.01);
    } else {
      // The thesis's laws alone run about half the command (measured 0.155 at 0.3, 0.310 at 0.6).
      EXPECT_LT(mean, 0.7 * command);
      EXPECT_GT(mean, 0.3 * command);
    }
  }
  const std::string md = slurp(dir_ / "speeds.md");
  EXPECT_NE(md.find("## Commanded vs achieved speed"), std::string::npos) << md;
  if (std::system("command -v gnuplot > /dev/null 2>&1") == 0) {
    EXPECT_TRUE(fs::exists(dir_ / "speeds.speed.png"));
    EXPECT_NE(slurp(dir_ / "speeds.speed.gp").find("achieved = commanded"), std::string::npos);
  }
}

TEST_F(SpeedStudyCli, ListCasesNamesTheCasesLeftOut) {
  std::ofstream(dir_ / "speeds.toml") << "[study]\nprogram = \"monopod\"\n"
                                         "[grid]\ncontroller.track = [false, true]\ncommand.speed = [0.6, 1.2]\n";
  const Result result = run("speeds.toml --list-cases", "hopsweep");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("2 controller.track=true;command.speed=0.6 controller.track=true command.speed=0.6\n"),
            std::string::npos)
      << result.out;
  EXPECT_NE(result.out.find("left out controller.track=true;command.speed=1.2: command.speed must be within [-1.1, 1.1]"),
            std::string::npos)
      << result.out;
}

}  // namespace
}  // namespace hopsim
