// Frames as the robot programs write them: counts, repeatability, replay from
// a log, every gait, and interrupts that leave no half-written PNG.
#include <gtest/gtest.h>

#include "cli_fixture.hpp"

namespace hopsim {
namespace {

using Frames = ProgramCli;

std::vector<std::string> listing(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST_F(Frames, LiveRunsRepeatAndReplayByteForByte) {
  ASSERT_EQ(run("--duration 2 --frames live --csv log.csv --summary-json s.json --quiet").exit_code, 0);
  ASSERT_EQ(run("--duration 2 --frames again --quiet").exit_code, 0);
  Result replay = run("--duration 2 --replay log.csv --frames replayed");
  ASSERT_EQ(replay.exit_code, 0) << replay.err;
  const auto live = listing(dir_ / "live");
  ASSERT_EQ(live.size(), 60u);  // 2 s x 30 fps
  EXPECT_EQ(live.front(), "frame_000001.png");
  EXPECT_EQ(live.back(), "frame_000060.png");
  EXPECT_EQ(listing(dir_ / "replayed"), live);
  for (const auto& name : live) {
    EXPECT_EQ(slurp(dir_ / "live" / name), slurp(dir_ / "again" / name)) << name;
    EXPECT_EQ(slurp(dir_ / "live" / name), slurp(dir_ / "replayed" / name)) << name;
  }
  const std::string json = slurp(dir_ / "s.json");
  for (const char* key : {"\"frames\": 60", "\"render_s\":", "\"encode_s\":"})
    EXPECT_NE(json.find(key), std::string::npos) << key;
}

TEST_F(Frames, EveryRobotAndGaitRenders) {
  const std::pair<std::string, std::string> cases[] = {
      {"monopod", "--dim 3"},           {"biped", ""},
      {"quadruped", "--gait trot"},     {"quadruped", "--gait pace"},
      {"quadruped", "--gait bound"},    {"quadruped", "--dim 2 --gait trot"},
      {"quadruped", "--dim 2 --gait bound"},
  };
  int n = 0;
  for (const auto& [program, args] : cases) {
    const std::string dir = "frames" + std::to_string(n++);
    Result r = run(args + " --duration 1 --fps 10 --size 160x120 --frames " + dir + " --quiet", program);
    ASSERT_EQ(r.exit_code, 0) << program << " " << args << ": " << r.err;
    EXPECT_EQ(listing(dir_ / dir).size(), 10u) << program << " " << args;
  }
}

TEST_F(Frames, InterruptLeavesOnlyWholeFrames) {
  const std::string frames = (dir_ / "frames").string();
  EXPECT_EQ(interrupt_after("monopod", {"--duration", "1000", "--frames", frames, "--size", "320x240", "--quiet"},
                            std::chrono::milliseconds(500), SIGTERM,
                            [&] { return fs::exists(fs::path(frames) / "frame_000001.png"); }),
            143);
  const auto names = listing(frames);
  ASSERT_FALSE(names.empty());
  for (size_t i = 0; i < names.size(); ++i) {
    char expected[32];
    std::snprintf(expected, sizeof expected, "frame_%06zu.png", i + 1);
    EXPECT_EQ(names[i], expected) << "a temporary left behind, or a gap in the numbering";
    const std::string bytes = slurp(fs::path(frames) / names[i]);
    // A whole PNG ends with its IEND chunk.
    ASSERT_GE(bytes.size(), 12u);
    EXPECT_EQ(bytes.substr(bytes.size() - 8, 4), "IEND") << names[i];
  }
}

}  // namespace
}  // namespace hopsim
