#include "hopsim/window/window_overlay.hpp"

#include <gtest/gtest.h>

namespace hopsim {
namespace {

std::string all(const std::vector<std::string>& lines) {
  std::string text;
  for (const auto& line : lines) text += line + "\n";
  return text;
}

TEST(WindowOverlay, ShowsTimeFactorSpeedCommandAndHeading) {
  RunStatus run;
  run.time = 1.25;
  run.has_motion = true;
  run.speed = 1.184;
  run.speed_command = 1.2;
  run.heading = -3.04;
  ViewStatus view;
  view.target_factor = 0.5;
  view.achieved_factor = 0.5;
  view.frames_per_second = 59.6;
  const std::string text = all(overlay_lines(run, view));
  EXPECT_NE(text.find("t = 1.250 s"), std::string::npos) << text;
  EXPECT_NE(text.find("real time x0.5"), std::string::npos) << text;
  EXPECT_NE(text.find("60 fps"), std::string::npos) << text;
  EXPECT_NE(text.find("speed 1.18 m/s (command 1.20)"), std::string::npos) << text;
  EXPECT_NE(text.find("heading -3.0 deg"), std::string::npos) << text;
  EXPECT_EQ(text.find("FELL"), std::string::npos) << text;
  EXPECT_EQ(text.find("CANNOT KEEP UP"), std::string::npos) << text;
  EXPECT_EQ(text.find("gait"), std::string::npos) << "no gait for a robot without one: " << text;
  run.gait = "bound";
  run.tracking = true;
  const std::string quadruped = all(overlay_lines(run, view));
  EXPECT_NE(quadruped.find("(command 1.20, tracking)"), std::string::npos) << quadruped;
  EXPECT_NE(quadruped.find("gait bound"), std::string::npos) << quadruped;
}

TEST(WindowOverlay, SaysWhenItFellAndWhenItCannotKeepUp) {
  RunStatus run;
  run.fell = true;
  run.fall_reason = "|pitch| above 45 deg";
  ViewStatus view;
  view.target_factor = 1;
  view.achieved_factor = 0.4;
  view.falling_behind = true;
  const std::string text = all(overlay_lines(run, view));
  EXPECT_NE(text.find("FELL: |pitch| above 45 deg"), std::string::npos) << text;
  EXPECT_NE(text.find("CANNOT KEEP UP: running at x0.40"), std::string::npos) << text;
  EXPECT_EQ(text.find("speed"), std::string::npos) << text;  // unknown in a replay
}

TEST(WindowOverlay, NamesPauseFrameWritingAndTheCamera) {
  ViewStatus view;
  view.paused = true;
  view.writing_frames = true;
  view.following = false;
  const std::string text = all(overlay_lines({}, view));
  EXPECT_NE(text.find("PAUSED"), std::string::npos) << text;
  EXPECT_NE(text.find("WRITING FRAMES"), std::string::npos) << text;
  EXPECT_NE(text.find("camera fixed"), std::string::npos) << text;
}

}  // namespace
}  // namespace hopsim
