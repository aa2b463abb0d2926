#include "hopsim/window/window_keys.hpp"

#include <gtest/gtest.h>

namespace hopsim {
namespace {

struct KeyCase {
  char key;
  bool ctrl;
  WindowAction action;
};

TEST(WindowKeys, CtrlKeysAreDrawstuffsAndPlainKeysThePrograms) {
  const KeyCase cases[] = {
      {'t', true, WindowAction::ToggleTextures}, {'s', true, WindowAction::ToggleShadows},
      {'p', true, WindowAction::TogglePause},    {'o', true, WindowAction::StepOnce},
      {'v', true, WindowAction::PrintViewpoint}, {'w', true, WindowAction::ToggleFrameWriting},
      {'x', true, WindowAction::Quit},           {'X', true, WindowAction::Quit},  // with Shift too
      {'r', true, WindowAction::None},           {'r', false, WindowAction::Restart},
      {'s', false, WindowAction::PrintViewpoint}, {'f', false, WindowAction::ToggleFollow},
      {'h', false, WindowAction::ToggleHelp},    {'i', false, WindowAction::ToggleOverlay},
      {'+', false, WindowAction::Faster},        {'=', false, WindowAction::Faster},
      {'-', false, WindowAction::Slower},
      {'t', false, WindowAction::ToggleTracking}, {'p', false, WindowAction::Push},
      {'1', false, WindowAction::ChooseGait1},   {'2', false, WindowAction::ChooseGait2},
      {'3', false, WindowAction::ChooseGait3},   {'4', false, WindowAction::ChooseGait4},
      // Without Ctrl, drawstuff's letters are not its commands.
      {'x', false, WindowAction::None},          {'o', false, WindowAction::None},
      {0, false, WindowAction::None},
  };
  for (const KeyCase& c : cases)
    EXPECT_EQ(action_for_key(c.key, c.ctrl), c.action) << (c.ctrl ? "Ctrl-" : "") << c.key;
}

TEST(WindowKeys, GaitKeysChooseTheGaitsInTableOrder) {
  EXPECT_EQ(gait_key_index(WindowAction::ChooseGait1), 0);
  EXPECT_EQ(gait_key_index(WindowAction::ChooseGait4), 3);
  EXPECT_EQ(gait_key_index(WindowAction::Push), -1);
}

TEST(WindowKeys, ArrowsDriveTheCommand) {
  EXPECT_EQ(action_for_arrow(ArrowKey::Up), WindowAction::SpeedUp);
  EXPECT_EQ(action_for_arrow(ArrowKey::Down), WindowAction::SpeedDown);
  EXPECT_EQ(action_for_arrow(ArrowKey::Left), WindowAction::TurnLeft);
  EXPECT_EQ(action_for_arrow(ArrowKey::Right), WindowAction::TurnRight);
}

TEST(WindowKeys, TheHelpNamesEveryKey) {
  std::string help;
  for (const std::string& line : window_help_lines()) help += line + "\n";
  for (const char* key : {"Ctrl-T", "Ctrl-S", "Ctrl-P", "Ctrl-O", "Ctrl-V", "Ctrl-W", "Ctrl-X", "left drag",
                          "right drag", "middle drag", "r ", "s ", "f ", "h ", "i ", "+ / -", "up / down",
                          "left / right", "t ", "p ", "1 2 3 4"})
    EXPECT_NE(help.find(key), std::string::npos) << key;
}

}  // namespace
}  // namespace hopsim
