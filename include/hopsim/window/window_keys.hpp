// What each key does in the window: drawstuff's Ctrl keys, then the thesis
// programs' own keys (r, s) and HopSim's (f, h, i, +, -, t, p, 1-3, the arrows). Pure: no X.
#pragma once

#include <string>
#include <vector>

namespace hopsim {

enum class WindowAction {
  None,
  ToggleTextures,      // Ctrl-T
  ToggleShadows,       // Ctrl-S
  TogglePause,         // Ctrl-P
  StepOnce,            // Ctrl-O: one physics step while paused
  PrintViewpoint,      // Ctrl-V, and s
  ToggleFrameWriting,  // Ctrl-W
  Quit,                // Ctrl-X
  Restart,             // r: the run again from t = 0
  ToggleFollow,        // f: the camera follows the robot or stays still
  ToggleHelp,          // h
  ToggleOverlay,       // i: the status lines
  Faster,              // +: twice the real-time factor
  Slower,              // -: half the real-time factor
  SpeedUp,             // arrow up: the speed command (command_keys)
  SpeedDown,           // arrow down
  TurnLeft,            // arrow left: the heading (3D)
  TurnRight,           // arrow right
  ToggleTracking,      // t: tracking mode on and off
  Push,                // p: a push on the body (command_keys: push_for_key)
  ChooseGait1,         // 1-4: the quadruped's gaits in gaits() order (trot, pace, bound, pronk)
  ChooseGait2,
  ChooseGait3,
  ChooseGait4,
};

// The index in gaits() a gait key chooses; -1 for other actions.
int gait_key_index(WindowAction action);

enum class ArrowKey { Up, Down, Left, Right };
WindowAction action_for_arrow(ArrowKey arrow);

// `key` is the character the key types (lower case for letters); `ctrl` whether Ctrl is held.
WindowAction action_for_key(char key, bool ctrl);

// The help the window shows on h: one line per key and mouse button.
std::vector<std::string> window_help_lines();

}  // namespace hopsim
