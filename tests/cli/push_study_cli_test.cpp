// A push-recovery study as a user runs it (issue 14 item 2): hopsweep on a
// small grid of impulses and directions writes the falls per case, the
// largest impulse survived per direction in the Markdown and the polar plot.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "cli_fixture.hpp"
#include "hopsim/study/study_csv.hpp"

namespace hopsim {
namespace {

class PushStudyCli : public ProgramCli {};

TEST_F(PushStudyCli, TheLargestImpulseSurvivedPerDirection) {
  // The 2D monopod tracking 0.5 m/s survives 4 N s forward and 3 back in 20
  // runs (README, Pushes); 40 N s, 2.9 m/s on its 13.7 kg, throws it over
  // (at 30 N s one run of these four rides it out).
  std::ofstream(dir_ / "pushes.toml") << "[study]\nprogram = \"monopod\"\ndim = 2\nduration_s = 20.0\nperturb = 4\n"
                                         "[base]\ncontroller.track = true\ncommand.speed = 0.5\n"
                                         "[grid]\ncommand.push_direction_deg = [0, 180]\n"
                                         "command.push_impulse_ns = [0, 3, 40]\n";
  const Result result = run("pushes.toml --out pushes.csv --jobs 2 --quiet", "hopsweep");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const CsvTable csv = read_csv((dir_ / "pushes.csv").string());
  const auto column = [&](const std::string& name) {
    const auto it = std::find(csv.header.begin(), csv.header.end(), name);
    EXPECT_NE(it, csv.header.end()) << name;
    return static_cast<size_t>(it - csv.header.begin());
  };
  const size_t impulse = column("command.push_impulse_ns"), falls = column("falls");
  ASSERT_EQ(csv.rows.size(), 6u);
  for (const CsvRow& row : csv.rows) {
    SCOPED_TRACE(row[0]);
    if (row[impulse] == "40")
      EXPECT_EQ(row[falls], "4");
    else
      EXPECT_EQ(row[falls], "0");
  }
  const std::string md = slurp(dir_ / "pushes.md");
  EXPECT_NE(md.find("## Push recovery"), std::string::npos) << md;
  EXPECT_NE(md.find("| 0 | 3 | 40 (4/4) |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 180 | 3 | 40 (4/4) |"), std::string::npos) << md;
  EXPECT_NE(md.find("A quarter of the robot's momentum at its unpushed speed: 1.7"), std::string::npos) << md;
  if (std::system("command -v gnuplot > /dev/null 2>&1") == 0) {
    EXPECT_TRUE(fs::exists(dir_ / "pushes.push.png"));
    EXPECT_NE(slurp(dir_ / "pushes.push.gp").find("set polar"), std::string::npos);
  }
}

TEST_F(PushStudyCli, APlanarRobotIsPushedForwardOrBack) {
  std::ofstream(dir_ / "pushes.toml") << "[study]\nprogram = \"monopod\"\ndim = 2\n"
                                         "[grid]\ncommand.push_direction_deg = [0, 90]\ncommand.push_impulse_ns = [1]\n";
  const Result result = run("pushes.toml --list-cases", "hopsweep");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("command.push_direction_deg: a 2D robot is pushed forward or back: 0 or 180 deg, got 90"),
            std::string::npos)
      << result.err;
}

}  // namespace
}  // namespace hopsim
