#include "hopsim/window/window_keys.hpp"

#include <gtest/gtest.h>

namespace hopsim {
namespace {

TEST(WindowKeys, CtrlKeysAreDrawstuffs) {
  EXPECT_EQ(action_for_key('t', true), WindowAction::ToggleTextures);
  EXPECT_EQ(action_for_key('s', true), WindowAction::ToggleShadows);
  EXPECT_EQ(action_for_key('p', true), WindowAction::TogglePause);
  EXPECT_EQ(action_for_key('o', true), WindowAction::StepOnce);
  EXPECT_EQ(action_for_key('v', true), WindowAction::PrintViewpoint);
  EXPECT_EQ(action_for_key('w', true), WindowAction::ToggleFrameWriting);
  EXPECT_EQ(action_for_key('x', true), WindowAction::Quit);
  EXPECT_EQ(action_for_key('X', true), WindowAction::Quit);  // with Shift too
  EXPECT_EQ(action_for_key('r', true), WindowAction::None);
}

TEST(WindowKeys, PlainKeysAreThePrograms) {
  EXPECT_EQ(action_for_key('r', false), WindowAction::Restart);
  EXPECT_EQ(action_for_key('s', false), WindowAction::PrintViewpoint);
  EXPECT_EQ(action_for_key('f', false), WindowAction::ToggleFollow);
  EXPECT_EQ(action_for_key('h', false), WindowAction::ToggleHelp);
  EXPECT_EQ(action_for_key('i', false), WindowAction::ToggleOverlay);
  EXPECT_EQ(action_for_key('+', false), WindowAction::Faster);
  EXPECT_EQ(action_for_key('=', false), WindowAction::Faster);
  EXPECT_EQ(action_for_key('-', false), WindowAction::Slower);
  // Without Ctrl, drawstuff's letters are not its commands.
  EXPECT_EQ(action_for_key('t', false), WindowAction::None);
  EXPECT_EQ(action_for_key('x', false), WindowAction::None);
  EXPECT_EQ(action_for_key(0, false), WindowAction::None);
}

TEST(WindowKeys, TheHelpNamesEveryKey) {
  std::string help;
  for (const std::string& line : window_help_lines()) help += line + "\n";
  for (const char* key : {"Ctrl-T", "Ctrl-S", "Ctrl-P", "Ctrl-O", "Ctrl-V", "Ctrl-W", "Ctrl-X", "left drag",
                          "right drag", "middle drag", "r ", "s ", "f ", "h ", "i ", "+ / -"})
    EXPECT_NE(help.find(key), std::string::npos) << key;
}

}  // namespace
}  // namespace hopsim
