// Thesis 3.2, conclusions 1-6, as trends over small grids of the 2D monopod
// (every other parameter the robot file's). Hopping is chaotic (SPEC section
// 2), so each grid point is an ensemble of perturbed runs and the trend is
// read from ensemble means, with no fall allowed at any point.
//
// The grids stay inside the region where the default monopod hops stably
// (measured with hopsweep --perturb 8: k2 20, k3 1500, k4 400 and k5 below
// 280 fall in some runs, so they are left out). Measured means, 10 s runs:
//   ks 1750..3000:  apex 0.591, 0.616, 0.665, 0.709 m
//   k1 60..200:     leg settle 0.293, 0.198, 0.130, 0.099 s
//   k2 15..5:       leg settle 0.300, 0.198, 0.132, 0.085 s
//   k3 1250..500:   pitch mean -3.32, -3.63, -3.92, -4.31 deg
//   k4 350..200:    pitch mean -3.29, -3.63, -3.84, -4.02 deg
//   k5 280..350:    pitch mean -3.63, -3.91, -4.07 deg
// Ensemble standard deviations are 0.01-0.04 deg and a few ms, far below
// the steps; each step must exceed twice the larger of the two spreads.
#include <gtest/gtest.h>

#include <cmath>

#include "hopsim/study/study.hpp"
#include "hopsim/study/study_runner.hpp"
#include "study_test_support.hpp"

namespace hopsim {
namespace {

using test::StudyDirectory;

struct Trend {
  const char* name;
  const char* axis;    // robot key = [values], in the order the metric should fall or rise
  const char* metric;  // ensemble mean column base
  int direction;       // +1: the metric rises along the axis; -1: falls
};

// gtest names the parameter by its name, not its bytes.
void PrintTo(const Trend& value, std::ostream* out) { *out << value.name; }

class ThesisConclusions : public StudyDirectory, public testing::WithParamInterface<Trend> {};

TEST_P(ThesisConclusions, HoldOverASmallGrid) {
  const Trend& trend = GetParam();
  const std::string text =
      std::string("[study]\nprogram = \"monopod\"\ndim = 2\nduration_s = 10.0\nperturb = 6\n[grid]\n") + trend.axis +
      "\n";
  test::write_text(dir_ / "trend.toml", text);
  const Study study = load_study((dir_ / "trend.toml").string());
  SweepOptions options;
  options.out_path = (dir_ / "trend.csv").string();
  options.jobs = 2;
  run_sweep(study, options, nullptr);
  const CsvTable table = read_csv(options.out_path);
  auto col = [&](const std::string& name) {
    return static_cast<size_t>(std::find(table.header.begin(), table.header.end(), name) - table.header.begin());
  };
  const size_t mean = col(std::string(trend.metric) + "_mean"), spread = col(std::string(trend.metric) + "_std");
  const size_t key = 2;
  ASSERT_LT(mean, table.header.size());
  ASSERT_GE(table.rows.size(), 3u);
  for (const auto& row : table.rows) ASSERT_EQ(row[col("falls")], "0") << trend.name << " at " << row[key];
  for (size_t i = 1; i < table.rows.size(); ++i) {
    const double before = std::stod(table.rows[i - 1][mean]), after = std::stod(table.rows[i][mean]);
    const double noise = 2 * std::max(std::stod(table.rows[i - 1][spread]), std::stod(table.rows[i][spread]));
    EXPECT_GT(trend.direction * (after - before), noise)
        << trend.name << ": " << trend.metric << " " << before << " at " << table.rows[i - 1][key] << " -> " << after
        << " at " << table.rows[i][key];
  }
}

INSTANTIATE_TEST_SUITE_P(
    Thesis32, ThesisConclusions,
    testing::Values(
        // 1. Increasing ks makes the robot jump higher.
        Trend{"KsUpHopsHigher", "controller.ks = [1750.0, 2000.0, 2500.0, 3000.0]", "apex_median_m", +1},
        // 2. Increasing k1 makes the leg reach its target (the neutral point) sooner after lift-off.
        Trend{"K1UpLegSettlesSooner", "controller.k1 = [60.0, 100.0, 150.0, 200.0]", "leg_settle_s", -1},
        // 3. Decreasing k2 does the same.
        Trend{"K2DownLegSettlesSooner", "controller.k2 = [15.0, 10.0, 7.0, 5.0]", "leg_settle_s", -1},
        // 4. Decreasing k3 makes the body tilt backwards (lower mean pitch).
        Trend{"K3DownTiltsBack", "controller.k3 = [1250.0, 1000.0, 750.0, 500.0]", "pitch_mean_deg", -1},
        // 5. Decreasing k4 makes the body tilt backwards.
        Trend{"K4DownTiltsBack", "controller.k4 = [350.0, 300.0, 250.0, 200.0]", "pitch_mean_deg", -1},
        // 6. Increasing k5 makes the body tilt backwards.
        Trend{"K5UpTiltsBack", "controller.k5 = [280.0, 320.0, 350.0]", "pitch_mean_deg", -1}),
    [](const testing::TestParamInfo<Trend>& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace hopsim
