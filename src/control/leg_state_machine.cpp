#include "hopsim/control/leg_state_machine.hpp"

namespace hopsim {

bool LegStateMachine::update(Phase first, Phase second) {
  const bool sky1 = first == Phase::Sky, sky2 = second == Phase::Sky;
  const State before = state_;
  switch (state_) {
    case State::SecondStance:
      if (sky1 && sky2) state_ = State::FirstPreparing;
      break;
    case State::FirstPreparing:
      if (!sky1 && sky2) {
        state_ = State::FirstStance;
        ++stance_counts_[0];
      }
      break;
    case State::FirstStance:
      if (sky1 && sky2) state_ = State::SecondPreparing;
      break;
    case State::SecondPreparing:
      if (sky1 && !sky2) {
        state_ = State::SecondStance;
        ++stance_counts_[1];
      }
      break;
  }
  return state_ != before;
}

int LegStateMachine::active_leg() const {
  return state_ == State::FirstPreparing || state_ == State::FirstStance ? 0 : 1;
}

}  // namespace hopsim
