// Study files: the shipped thesis studies hold the thesis's columns, and
// every kind of bad study file stops hopsweep with one clear line, exit 2,
// before anything is written.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "hopsim/core/errors.hpp"
#include "hopsim/study/study.hpp"
#include "hopsim/study/study_measures.hpp"
#include "hopsim/study/study_csv.hpp"
#include "hopsim/study/summary_serialization.hpp"
#include "study_test_support.hpp"

namespace hopsim {
namespace {

using test::StudyDirectory;
namespace fs = std::filesystem;

std::string studies(const std::string& file) { return std::string(HOPSIM_SOURCE_DIR) + "/robots/studies/" + file; }

std::vector<std::string> ids(const Study& s) {
  std::vector<std::string> out;
  for (const auto& c : s.cases) out.push_back(c.id);
  return out;
}

std::string value(const Study& s, const std::string& id, const std::string& key) {
  auto c = std::find_if(s.cases.begin(), s.cases.end(), [&](const StudyCase& x) { return x.id == id; });
  auto k = std::find(s.parameter_keys.begin(), s.parameter_keys.end(), key);
  if (c == s.cases.end() || k == s.parameter_keys.end()) return "?";
  return c->parameter_values[static_cast<size_t>(k - s.parameter_keys.begin())];
}

TEST(ShippedStudies, Table31HasTheThesisColumns) {
  const Study s = load_study(studies("thesis_table_3_1.toml"));
  std::vector<std::string> expected{"T3.1-orig"};
  for (int i = 1; i <= 11; ++i) expected.push_back("T3.1-" + std::to_string(i));
  EXPECT_EQ(ids(s), expected);
  EXPECT_EQ(s.parameter_keys,
            (std::vector<std::string>{"body.mass", "leg.mass", "slider.mass", "controller.ks", "controller.k1",
                                      "controller.k2", "controller.k3", "controller.k4", "controller.k5"}));
  EXPECT_EQ(value(s, "T3.1-orig", "slider.mass"), "0.7");
  EXPECT_EQ(value(s, "T3.1-1", "controller.ks"), "2613");
  EXPECT_EQ(value(s, "T3.1-7", "controller.k3"), "100");
  EXPECT_EQ(value(s, "T3.1-11", "controller.k2"), "5");
  EXPECT_DOUBLE_EQ(s.duration_s, 10);
  EXPECT_EQ(s.perturb_runs, 20);  // ensembles: a chaotic system's single run decides nothing
  EXPECT_DOUBLE_EQ(s.perturb_amplitude, 0.01);
}

TEST(ShippedStudies, Table32HasTheThesisColumns) {
  const Study s = load_study(studies("thesis_table_3_2.toml"));
  std::vector<std::string> expected{"T3.2-orig"};
  for (int i = 1; i <= 7; ++i) expected.push_back("T3.2-" + std::to_string(i));
  EXPECT_EQ(ids(s), expected);
  EXPECT_EQ(value(s, "T3.2-2", "controller.ks"), "12923");
  EXPECT_EQ(value(s, "T3.2-1", "leg.mass"), "6");
}

TEST(ShippedStudies, Table33RunsBothEndsOfARangeAndDefaultsAMissingValue) {
  const Study s = load_study(studies("thesis_table_3_3.toml"));
  std::vector<std::string> expected{"T3.3-orig", "T3.3-1", "T3.3-2",  "T3.3-3",  "T3.3-4", "T3.3-5a", "T3.3-5b",
                                    "T3.3-6",    "T3.3-7", "T3.3-8a", "T3.3-8b", "T3.3-9", "T3.3-10", "T3.3-11"};
  EXPECT_EQ(ids(s), expected);
  EXPECT_EQ(value(s, "T3.3-5a", "controller.ks"), "2000");
  EXPECT_EQ(value(s, "T3.3-5b", "controller.ks"), "3000");
  EXPECT_EQ(value(s, "T3.3-8a", "controller.ks"), "2000");
  EXPECT_EQ(value(s, "T3.3-8b", "controller.ks"), "5000");
  EXPECT_EQ(value(s, "T3.3-11", "controller.k5"), "280");  // not in the thesis: the robot file's value
  EXPECT_DOUBLE_EQ(s.specs.back().controller.k5, 280);
}

TEST(ShippedStudies, Figure31IsTheNineByThirtyOneGrid) {
  const Study s = load_study(studies("thesis_figure_3_1.toml"));
  ASSERT_EQ(s.cases.size(), 279u);
  ASSERT_EQ(s.axes.size(), 2u);
  EXPECT_EQ(s.axes[0].key, "body.mass");  // varies slowest
  EXPECT_EQ(s.axes[1].values.front(), "500");
  EXPECT_EQ(s.axes[1].values.back(), "8000");
  EXPECT_EQ(s.cases[0].id, "body.mass=5;controller.ks=500");
  EXPECT_EQ(s.cases[1].id, "body.mass=5;controller.ks=750");
  EXPECT_EQ(s.cases[278].id, "body.mass=30;controller.ks=8000");
  EXPECT_DOUBLE_EQ(s.specs[31].body.mass, 7.5);
  EXPECT_DOUBLE_EQ(s.specs[31].controller.ks, 500);
}

TEST(ShippedStudies, EveryShippedStudyLoads) {
  size_t count = 0;
  for (const auto& entry : fs::directory_iterator(studies(""))) {
    if (entry.path().extension() != ".toml") continue;
    EXPECT_NO_THROW(load_study(entry.path().string())) << entry.path();
    ++count;
  }
  // The four thesis studies, the eight speed studies, the eight push studies
  // and the 3D bound's over its roll stiffness and over its speed term about
  // x, the 24 blind-terrain studies (a step, a slope and rough ground for
  // each robot and gait), and the biped's two on the stairs (by its options, and by speed).
  EXPECT_EQ(count, 48u);
}

// Each robot and gait: thesis and tracking mode, from rest to each mode's top
// speed (the robot file's limit in force), 20 perturbed runs of 30 s.
TEST(ShippedStudies, SpeedStudiesRunBothModesUpToEachModesTopSpeed) {
  struct Expected {
    const char* file;
    const char* program;
    int dim;
    const char* gait;
    size_t thesis_speeds, tracking_speeds;
  };
  for (const Expected& e : {Expected{"speed_monopod2d.toml", "monopod", 2, "", 6, 5},
                            Expected{"speed_monopod3d.toml", "monopod", 3, "", 6, 6},
                            Expected{"speed_biped.toml", "biped", 2, "", 5, 6},
                            Expected{"speed_quadruped3d_trot.toml", "quadruped", 3, "trot", 5, 6},
                            Expected{"speed_quadruped3d_pace.toml", "quadruped", 3, "pace", 5, 6},
                            Expected{"speed_quadruped3d_bound.toml", "quadruped", 3, "bound", 6, 5},
                            Expected{"speed_quadruped2d_trot.toml", "quadruped", 2, "trot", 5, 7},
                            Expected{"speed_quadruped2d_bound.toml", "quadruped", 2, "bound", 5, 4}}) {
    SCOPED_TRACE(e.file);
    const Study s = load_study(studies(e.file));
    EXPECT_EQ(s.program, e.program);
    EXPECT_EQ(s.dim, e.dim);
    EXPECT_EQ(s.gait, e.gait);
    EXPECT_EQ(s.parameter_keys, (std::vector<std::string>{"controller.track", "command.speed"}));
    EXPECT_DOUBLE_EQ(s.duration_s, 30);
    EXPECT_EQ(s.perturb_runs, 20);
    double thesis_top = 0, tracking_top = 0;
    size_t thesis = 0, tracking = 0;
    for (size_t i = 0; i < s.cases.size(); ++i) {
      const bool tracks = s.specs[i].controller.track;
      (tracks ? tracking : thesis) += 1;
      double& top = tracks ? tracking_top : thesis_top;
      top = std::max(top, s.cases[i].command.speed_mps);
    }
    EXPECT_EQ(thesis, e.thesis_speeds);
    EXPECT_EQ(tracking, e.tracking_speeds);
    EXPECT_EQ(thesis + tracking + s.skipped_cases.size(), 2 * s.axes[1].values.size());
    // The last speed each mode runs is its limit in force.
    EXPECT_DOUBLE_EQ(thesis_top, s.specs.front().controller.max_speed);
    EXPECT_DOUBLE_EQ(tracking_top, s.specs.back().controller.track_max_speed);
  }
}

TEST(ShippedStudies, BareNamesAreFoundInRobotsStudies) {
  EXPECT_EQ(load_study("thesis_table_3_2.toml").cases.size(), 8u);
}

TEST(StudyFiles, BaseOverridesEveryCaseAndACaseWins) {
  const Study s = parse_study(
      "[study]\nprogram = \"monopod\"\n[base]\ncontroller.k5 = 300.0\nworld.cfm = 1e-10\n"
      "[[case]]\nid = \"plain\"\ncontroller.ks = 2500.0\n[[case]]\nid = \"own k5\"\ncontroller.k5 = 320.0\n",
      "inline.toml");
  ASSERT_EQ(s.specs.size(), 2u);
  EXPECT_DOUBLE_EQ(s.specs[0].controller.k5, 300);
  EXPECT_DOUBLE_EQ(s.specs[0].world.cfm, 1e-10);
  EXPECT_DOUBLE_EQ(s.specs[1].controller.k5, 320);
  EXPECT_DOUBLE_EQ(s.specs[1].controller.ks, 2000);  // the robot file's
  // Parameter columns: what cases vary, in robot-file order, with the values each runs with.
  EXPECT_EQ(s.parameter_keys, (std::vector<std::string>{"controller.ks", "controller.k5"}));
  EXPECT_EQ(s.cases[1].parameter_values, (std::vector<std::string>{"2000", "320"}));
  EXPECT_EQ(s.cases[0].parameter_values, (std::vector<std::string>{"2500", "300"}));
}

TEST(StudyFiles, GridAxesFollowTheRobotFileOrderAndRangesAreExact) {
  const Study s = parse_study(
      "[study]\nprogram = \"monopod\"\n[grid]\ncontroller.k3 = [900.0, 1100.0]\n"
      "body.mass = { from = 0.1, to = 0.7, step = 0.1 }\n",
      "inline.toml");
  ASSERT_EQ(s.axes.size(), 2u);
  EXPECT_EQ(s.axes[0].key, "body.mass");
  // Each value from its index, to 12 digits (what the user wrote, not 0.30000000000000004), the end included.
  EXPECT_EQ(s.axes[0].values, (std::vector<std::string>{"0.1", "0.2", "0.3", "0.4", "0.5", "0.6", "0.7"}));
  EXPECT_EQ(s.cases.size(), 14u);
  EXPECT_EQ(s.cases[1].id, "body.mass=0.1;controller.k3=1100");
}

TEST(StudyFiles, ATerrainStudyScalesItsTerrainPerCase) {
  const Study s = load_study(studies("terrain_step_monopod2d.toml"));
  ASSERT_TRUE(s.terrain);
  ASSERT_EQ(s.terrain->steps.size(), 1u);
  EXPECT_EQ(s.terrain->steps[0].height_m, 0.05);
  ASSERT_EQ(s.cases.size(), 12u);
  EXPECT_EQ(s.cases.front().command.terrain_scale, -8);
  EXPECT_EQ(value(s, s.cases.back().id, "command.terrain_scale"), "8");
}

TEST(StudyFiles, ConditionsCanBeChanged) {
  const Study s = parse_study(
      "[study]\nprogram = \"monopod\"\n[conditions]\npitch_mean_max_deg = 2.5\n"
      "[grid]\ncontroller.ks = [2000.0]\n",
      "inline.toml");
  EXPECT_DOUBLE_EQ(s.limits.pitch_mean_max_deg, 2.5);
  EXPECT_DOUBLE_EQ(s.limits.pitch_rms_max_deg, default_stability_limits().pitch_rms_max_deg);
}

TEST(StudyResults, SummariesCrossThePipeExactly) {
  Summary s;
  s.set("a", 0.1 + 0.2);
  s.set("b", 7L);
  s.set("c", true);
  s.set("d", SummaryValue());
  s.set("e", std::string("body touched the ground"));
  s.set("f", std::nan(""));
  const Summary back = deserialize_summary(serialize_summary(s));
  ASSERT_EQ(back.fields.size(), s.fields.size());
  EXPECT_EQ(std::get<double>(back.fields[0].second), 0.1 + 0.2);
  EXPECT_EQ(std::get<long>(back.fields[1].second), 7);
  EXPECT_TRUE(std::get<bool>(back.fields[2].second));
  EXPECT_TRUE(std::holds_alternative<std::monostate>(back.fields[3].second));
  EXPECT_EQ(std::get<std::string>(back.fields[4].second), "body touched the ground");
  EXPECT_TRUE(std::isnan(std::get<double>(back.fields[5].second)));
}

TEST_F(StudyDirectory, CsvCellsRoundTripAndATornLastRowIsDropped) {
  const CsvRow row{"body.mass=5;leg=[1, 2]", "say \"hi\"", "", "0.1"};
  test::write_text(dir_ / "t.csv", csv_line({"a", "b", "c", "d"}) + csv_line(row) + "torn,ro");
  const CsvTable t = read_csv((dir_ / "t.csv").string());
  ASSERT_EQ(t.rows.size(), 1u);
  EXPECT_EQ(t.rows[0], row);
}

constexpr const char* kHeader = "[study]\nprogram = \"monopod\"\ndim = 2\nduration_s = 1.0\n";

struct BadStudy {
  const char* name;
  std::string text;
  std::vector<std::string> message_parts;  // each must appear in the one-line message
};

// gtest names the parameter by its name, not its bytes.
void PrintTo(const BadStudy& value, std::ostream* out) { *out << value.name; }

class BadStudyFiles : public StudyDirectory, public testing::WithParamInterface<BadStudy> {};

TEST_P(BadStudyFiles, ExitTwoWithOneClearLineAndWriteNothing) {
  const BadStudy& bad = GetParam();
  test::write_text(dir_ / "bad.toml", bad.text);
  const auto result = shell(hopsweep() + " bad.toml --out out.csv --jobs 2");
  EXPECT_EQ(result.exit_code, 2) << result.err;
  EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
  EXPECT_NE(result.err.find("bad.toml"), std::string::npos) << result.err;
  for (const auto& part : bad.message_parts) EXPECT_NE(result.err.find(part), std::string::npos) << result.err;
  for (const char* file : {"out.csv", "out.csv.partial", "out.md", "out.png"})
    EXPECT_FALSE(fs::exists(dir_ / file)) << file;
}

INSTANTIATE_TEST_SUITE_P(
    Kinds, BadStudyFiles,
    testing::Values(
        BadStudy{
            "UnknownSection", std::string(kHeader) + "[grids]\ncontroller.ks = [1]\n", {"grids", "allowed", "grid"}},
        BadStudy{"UnknownStudyKey",
                 "[study]\nprogram = \"monopod\"\nduration = 3.0\n[grid]\ncontroller.ks = [2000]\n",
                 {"study.duration", "duration_s"}},
        BadStudy{"BadProgram",
                 "[study]\nprogram = \"hexapod\"\n[grid]\ncontroller.ks = [2000]\n",
                 {"study.program", "monopod", "quadruped"}},
        BadStudy{"BadDim",
                 "[study]\nprogram = \"monopod\"\ndim = 4\n[grid]\ncontroller.ks = [2000]\n",
                 {"study.dim", "2 or 3"}},
        BadStudy{"BadDuration",
                 "[study]\nprogram = \"monopod\"\nduration_s = -1.0\n[grid]\ncontroller.ks = [2000]\n",
                 {"study.duration_s"}},
        BadStudy{"GaitForTheMonopod",
                 "[study]\nprogram = \"monopod\"\ngait = \"trot\"\n[grid]\ncontroller.ks = [2000]\n",
                 {"study.gait", "quadruped"}},
        BadStudy{"NegativePerturb",
                 std::string(kHeader) + "perturb = -3\n[grid]\ncontroller.ks = [2000]\n",
                 {"study.perturb"}},
        BadStudy{"EmptyGrid", std::string(kHeader) + "[grid]\n", {"grid", "empty grid"}},
        BadStudy{"MissingTerrain",
                 "[study]\nprogram = \"monopod\"\nterrain = \"nowhere.toml\"\n[grid]\ncontroller.ks = [2000]\n",
                 {"study.terrain", "nowhere.toml", "cannot open terrain file"}},
        BadStudy{"TerrainScaleWithoutTerrain", std::string(kHeader) + "[grid]\ncommand.terrain_scale = [1, 2]\n",
                 {"command.terrain_scale", "give study.terrain"}},
        BadStudy{
            "EmptyAxis", std::string(kHeader) + "[grid]\ncontroller.ks = []\n", {"grid.controller.ks", "empty axis"}},
        BadStudy{"BadRange",
                 std::string(kHeader) + "[grid]\ncontroller.ks = { from = 3000.0, to = 2000.0, step = 250.0 }\n",
                 {"grid.controller.ks", "from"}},
        BadStudy{"RangeWithoutStep",
                 std::string(kHeader) + "[grid]\ncontroller.ks = { from = 2000.0, to = 3000.0 }\n",
                 {"grid.controller.ks", "step"}},
        BadStudy{"UnknownGridKey",
                 std::string(kHeader) + "[grid]\ncontroller.kz = [1.0]\n",
                 {"controller.kz", "controller.ks"}},
        BadStudy{"BadGridValue", std::string(kHeader) + "[grid]\nbody.mass = [10.0, -2.0]\n", {"body.mass", "-2"}},
        BadStudy{"NoCases", kHeader, {"nothing to run"}},
        BadStudy{"CasesAndGrid",
                 std::string(kHeader) + "[[case]]\nid = \"a\"\n[grid]\ncontroller.ks = [2000]\n",
                 {"not both"}},
        BadStudy{"DuplicateCaseIds",
                 std::string(kHeader) +
                     "[[case]]\nid = \"a\"\ncontroller.ks = 2000\n[[case]]\nid = \"a\"\ncontroller.ks = 2500\n",
                 {"case a", "duplicate"}},
        BadStudy{"CaseWithoutId", std::string(kHeader) + "[[case]]\ncontroller.ks = 2000\n", {"case 1", "id"}},
        BadStudy{"UnknownCaseKey",
                 std::string(kHeader) + "[[case]]\nid = \"a\"\nslider.weight = 2.0\n",
                 {"case a", "slider.weight", "slider.mass"}},
        BadStudy{
            "BadCaseValue", std::string(kHeader) + "[[case]]\nid = \"a\"\nleg.mass = nan\n", {"case a", "leg.mass"}},
        BadStudy{"WrongTypeCaseValue",
                 std::string(kHeader) + "[[case]]\nid = \"a\"\ncontroller.k1 = \"fast\"\n",
                 {"case a", "controller.k1"}},
        BadStudy{"UnknownCondition",
                 std::string(kHeader) + "[conditions]\npitch_max = 3.0\n[grid]\ncontroller.ks = [2000]\n",
                 {"conditions.pitch_max", "pitch_mean_max_deg"}},
        BadStudy{"SyntaxError", std::string(kHeader) + "[grid\n", {"syntax error"}},
        BadStudy{"SpeedBeyondTheLimit",
                 std::string(kHeader) + "[[case]]\nid = \"a\"\ncommand.speed = 1.5\n",
                 {"case a", "command.speed", "controller.max_speed", "1.2"}},
        BadStudy{"SpeedNoGridCaseCanRun",
                 std::string(kHeader) + "[grid]\ncontroller.track = [false, true]\ncommand.speed = [0.5, 9.0]\n",
                 {"grid.command.speed", "no case can run 9"}},
        BadStudy{"HeadingIn2d",
                 std::string(kHeader) + "[[case]]\nid = \"a\"\ncommand.heading_deg = 90.0\n",
                 {"case a", "command.heading_deg", "3D"}},
        BadStudy{"MissingRobotFile",
                 "[study]\nprogram = \"monopod\"\nrobot = \"nowhere.toml\"\n[grid]\ncontroller.ks = [2000]\n",
                 {"study.robot", "nowhere.toml"}}),
    [](const testing::TestParamInfo<BadStudy>& info) { return std::string(info.param.name); });

TEST_F(StudyDirectory, BadOptionsExitTwoAndWriteNothing) {
  for (const std::string options :
       {"--shard 4/4", "--shard 1", "--perturb -1", "--duration 0", "--jobs 0", "--perturb-amplitude 20"}) {
    const auto result = shell(hopsweep() + " thesis_table_3_1.toml --out out.csv " + options);
    EXPECT_EQ(result.exit_code, 2) << options << ": " << result.err;
    EXPECT_FALSE(fs::exists(dir_ / "out.csv")) << options;
    EXPECT_FALSE(fs::exists(dir_ / "out.csv.partial")) << options;
  }
}

TEST_F(StudyDirectory, HelpDefinesTheConditions) {
  const auto result = shell(hopsweep() + " --help");
  EXPECT_EQ(result.exit_code, 0);
  const std::string& help = result.out;
  for (const char* word : {"pitch_ok", "hop_ok", "placement_ok", "leg_settle_s", "--perturb", "--shard", "merge"})
    EXPECT_NE(help.find(word), std::string::npos) << word;
}

TEST_F(StudyDirectory, OutputOfAnotherStudyIsNotOverwritten) {
  ASSERT_EQ(shell(hopsweep() + " thesis_table_3_2.toml --out out.csv --duration 1 --perturb 0").exit_code, 0);
  const std::string before = test::slurp(dir_ / "out.csv");
  // The study's own setting, ensembles of 20, has other columns than the single runs there.
  const auto result = shell(hopsweep() + " thesis_table_3_2.toml --out out.csv --duration 1");
  EXPECT_EQ(result.exit_code, 2) << result.err;
  EXPECT_NE(result.err.find("--restart"), std::string::npos) << result.err;
  EXPECT_EQ(test::slurp(dir_ / "out.csv"), before);
}

}  // namespace
}  // namespace hopsim
