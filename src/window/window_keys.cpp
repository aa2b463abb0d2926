#include "hopsim/window/window_keys.hpp"

#include <cctype>

namespace hopsim {

WindowAction action_for_key(char key, bool ctrl) {
  const char letter = static_cast<char>(std::tolower(static_cast<unsigned char>(key)));
  if (ctrl) {
    switch (letter) {
      case 't': return WindowAction::ToggleTextures;
      case 's': return WindowAction::ToggleShadows;
      case 'p': return WindowAction::TogglePause;
      case 'o': return WindowAction::StepOnce;
      case 'v': return WindowAction::PrintViewpoint;
      case 'w': return WindowAction::ToggleFrameWriting;
      case 'x': return WindowAction::Quit;
      default: return WindowAction::None;
    }
  }
  switch (key) {
    case 'r': return WindowAction::Restart;
    case 's': return WindowAction::PrintViewpoint;
    case 'f': return WindowAction::ToggleFollow;
    case 'h': return WindowAction::ToggleHelp;
    case 'i': return WindowAction::ToggleOverlay;
    case '+': case '=': return WindowAction::Faster;
    case '-': return WindowAction::Slower;
    case 't': return WindowAction::ToggleTracking;
    case 'p': return WindowAction::Push;
    case '1': return WindowAction::ChooseGait1;
    case '2': return WindowAction::ChooseGait2;
    case '3': return WindowAction::ChooseGait3;
    case '4': return WindowAction::ChooseGait4;
    default: return WindowAction::None;
  }
}

int gait_key_index(WindowAction action) {
  switch (action) {
    case WindowAction::ChooseGait1: return 0;
    case WindowAction::ChooseGait2: return 1;
    case WindowAction::ChooseGait3: return 2;
    case WindowAction::ChooseGait4: return 3;
    default: return -1;
  }
}

WindowAction action_for_arrow(ArrowKey arrow) {
  switch (arrow) {
    case ArrowKey::Up: return WindowAction::SpeedUp;
    case ArrowKey::Down: return WindowAction::SpeedDown;
    case ArrowKey::Left: return WindowAction::TurnLeft;
    case ArrowKey::Right: return WindowAction::TurnRight;
  }
  return WindowAction::None;
}

std::vector<std::string> window_help_lines() {
  return {
      "left drag      turn: heading and pitch",
      "right drag     move sideways and forward",
      "middle drag    move sideways and up (or left+right)",
      "Ctrl-T / Ctrl-S  textures / shadows on and off",
      "Ctrl-P         pause;  Ctrl-O  one step while paused",
      "Ctrl-V or s    print the viewpoint and its --camera",
      "Ctrl-W         start / stop writing PNG frames",
      "Ctrl-X         quit (outputs complete up to now)",
      "r              restart the run at t = 0",
      "f              camera follows the robot / stays",
      "+ / -          real-time factor x2 / x0.5",
      "up / down      speed command +-0.1 m/s",
      "left / right   heading +-15 deg (3D)",
      "t              tracking mode on / off",
      "p              push the body to its left (2D: forward)",
      "1 2 3 4        quadruped: trot / pace / bound / pronk (next liftoff)",
      "i              status lines;  h  this help",
  };
}

}  // namespace hopsim
