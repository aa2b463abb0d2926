// The thesis's leg-state machine (section 4.1): which of two legs is active
// (controlled by the hopping laws) and which rests (retracted, mirrored).
// It sees only two filtered phases per step, so the biped runs it on its
// real legs and the quadruped on its two virtual legs.
#pragma once

#include <array>

#include "hopsim/core/contact_phase.hpp"

namespace hopsim {

class LegStateMachine {
 public:
  // The thesis's legState numbers.
  enum class State : int {
    FirstPreparing = 1,  // both in the air; leg 0 is active and prepares to land
    FirstStance = 2,     // leg 0 on the ground, leg 1 retracted
    SecondPreparing = 3, // both in the air; leg 1 is active and prepares to land
    SecondStance = 4,    // leg 1 on the ground, leg 0 retracted
  };

  // One step: the filtered phases of leg 0 and leg 1 (thesis legs 1 and 2).
  // Applies at most one transition:
  //   SKY  & SKY    in 4 -> 1      GROUND & SKY in 1 -> 2
  //   SKY  & SKY    in 2 -> 3      SKY & GROUND in 3 -> 4
  // Anything else keeps the state (a leg that never lands keeps it waiting).
  // Returns true when the state changed.
  bool update(Phase first, Phase second);

  // Both legs in the air, `active` (0 or 1) preparing to land: where a
  // regrouping of the legs (a gait switch) starts the machine again. Keeps the stance counts.
  void restart_in_flight(int active) { state_ = active == 0 ? State::FirstPreparing : State::SecondPreparing; }

  State state() const { return state_; }
  int state_number() const { return static_cast<int>(state_); }  // 1..4, as in the thesis
  int active_leg() const;   // 0 or 1: the leg the hopping laws drive
  int resting_leg() const { return 1 - active_leg(); }
  bool active_in_stance() const { return state_ == State::FirstStance || state_ == State::SecondStance; }
  // Stances entered by each leg so far (transitions into 2 and into 4).
  long stance_count(int leg) const { return stance_counts_.at(leg); }

 private:
  State state_ = State::FirstPreparing;
  std::array<long, 2> stance_counts_{};
};

}  // namespace hopsim
