// The thesis 4.1 leg-state machine on synthetic phase sequences.
#include "hopsim/control/leg_state_machine.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace hopsim {
namespace {

constexpr Phase S = Phase::Sky;
constexpr Phase G = Phase::Ground;
using State = LegStateMachine::State;

struct Step {
  Phase first, second;
};

// Feeds the steps and returns the state number after each one.
std::vector<int> run(LegStateMachine& machine, const std::vector<Step>& steps) {
  std::vector<int> states;
  for (const Step& s : steps) {
    machine.update(s.first, s.second);
    states.push_back(machine.state_number());
  }
  return states;
}

TEST(LegStateMachine, StartsInStateOneWithLegZeroActiveInTheAir) {
  LegStateMachine machine;
  EXPECT_EQ(machine.state(), State::FirstPreparing);
  EXPECT_EQ(machine.state_number(), 1);
  EXPECT_EQ(machine.active_leg(), 0);
  EXPECT_EQ(machine.resting_leg(), 1);
  EXPECT_FALSE(machine.active_in_stance());
  EXPECT_EQ(machine.stance_count(0), 0);
  EXPECT_EQ(machine.stance_count(1), 0);
}

TEST(LegStateMachine, FullCycleVisitsOneTwoThreeFourOne) {
  LegStateMachine machine;
  std::vector<int> states = run(machine, {{S, S}, {G, S}, {G, S}, {S, S}, {S, S}, {S, G}, {S, G}, {S, S}});
  EXPECT_EQ(states, (std::vector<int>{1, 2, 2, 3, 3, 4, 4, 1}));
  EXPECT_EQ(machine.stance_count(0), 1);
  EXPECT_EQ(machine.stance_count(1), 1);
}

TEST(LegStateMachine, ActiveAndRestingLegOfEachState) {
  LegStateMachine machine;
  struct Expected {
    Step step;
    int state, active;
    bool stance;
  };
  const std::vector<Expected> cycle = {
      {{G, S}, 2, 0, true}, {{S, S}, 3, 1, false}, {{S, G}, 4, 1, true}, {{S, S}, 1, 0, false}};
  for (const Expected& e : cycle) {
    EXPECT_TRUE(machine.update(e.step.first, e.step.second));
    EXPECT_EQ(machine.state_number(), e.state);
    EXPECT_EQ(machine.active_leg(), e.active);
    EXPECT_EQ(machine.resting_leg(), 1 - e.active);
    EXPECT_EQ(machine.active_in_stance(), e.stance);
  }
}

TEST(LegStateMachine, UpdateReportsWhetherTheStateChanged) {
  LegStateMachine machine;
  EXPECT_FALSE(machine.update(S, S));
  EXPECT_TRUE(machine.update(G, S));
  EXPECT_FALSE(machine.update(G, S));
}

TEST(LegStateMachine, CountsStancesOverManyAlternatingHops) {
  LegStateMachine machine;
  for (int hop = 0; hop < 50; ++hop)
    run(machine, {{S, S}, {G, S}, {G, S}, {S, S}, {S, G}, {S, G}, {S, S}});
  EXPECT_EQ(machine.stance_count(0), 50);
  EXPECT_EQ(machine.stance_count(1), 50);
  EXPECT_EQ(machine.state_number(), 1);
}

// Leg 0 never lands: the machine waits in state 1; the resting leg touching
// the ground alone does not make it active.
TEST(LegStateMachine, MissedTouchdownOfTheActiveLegKeepsStateOne) {
  LegStateMachine machine;
  std::vector<int> states = run(machine, {{S, S}, {S, G}, {S, G}, {S, S}, {S, G}, {S, S}});
  EXPECT_EQ(states, (std::vector<int>(6, 1)));
  EXPECT_EQ(machine.stance_count(0), 0);
  EXPECT_EQ(machine.stance_count(1), 0);
}

// Same for leg 1 in state 3: leg 0 landing again does not re-enter state 2.
TEST(LegStateMachine, MissedTouchdownOfLegOneKeepsStateThree) {
  LegStateMachine machine;
  run(machine, {{G, S}, {S, S}});
  ASSERT_EQ(machine.state_number(), 3);
  std::vector<int> states = run(machine, {{G, S}, {G, S}, {S, S}, {G, S}});
  EXPECT_EQ(states, (std::vector<int>(4, 3)));
  EXPECT_EQ(machine.stance_count(0), 1);
}

// Both feet land on the same step: the rules need the other foot in the air,
// so nothing happens until the resting foot lifts; then the active leg's
// stance starts.
TEST(LegStateMachine, BothLandTogetherWaitsForTheRestingFootToLift) {
  LegStateMachine machine;
  std::vector<int> states = run(machine, {{G, G}, {G, G}, {G, S}, {S, S}});
  EXPECT_EQ(states, (std::vector<int>{1, 1, 2, 3}));
  EXPECT_EQ(machine.stance_count(0), 1);
}

// ... and if both lift together again, the active leg's stance never happened.
TEST(LegStateMachine, BothLandAndLiftTogetherIsNoStance) {
  LegStateMachine machine;
  std::vector<int> states = run(machine, {{G, G}, {G, G}, {S, S}});
  EXPECT_EQ(states, (std::vector<int>{1, 1, 1}));
  EXPECT_EQ(machine.stance_count(0), 0);
}

// The resting foot brushing the ground during the active stance (GROUND &
// GROUND in state 2) does not end the stance; the stance ends when both are up.
TEST(LegStateMachine, RestingFootBrushDuringStanceIsIgnored) {
  LegStateMachine machine;
  std::vector<int> states = run(machine, {{G, S}, {G, G}, {G, S}, {G, G}, {S, G}, {S, S}});
  EXPECT_EQ(states, (std::vector<int>{2, 2, 2, 2, 2, 3}));
}

// Chatter on the resting leg's phase while the active leg flies (state 3 after
// leg 0's stance, leg 0 flickering): no transition back to leg 0.
TEST(LegStateMachine, ChatterOfTheRestingLegInFlightIsIgnored) {
  LegStateMachine machine;
  run(machine, {{G, S}, {S, S}});
  std::vector<int> states = run(machine, {{G, S}, {S, S}, {G, S}, {S, S}, {S, G}});
  EXPECT_EQ(states, (std::vector<int>{3, 3, 3, 3, 4}));
  EXPECT_EQ(machine.stance_count(0), 1);
  EXPECT_EQ(machine.stance_count(1), 1);
}

// The machine trusts its input: a flicker of the active leg's phase (a
// GROUND-SKY-GROUND that the contact filter did not ride over) ends the stance
// and hands over to the other leg. This is why it is fed filtered phases, never
// the raw contact bit.
TEST(LegStateMachine, ActivePhaseFlickerEndsTheStance) {
  LegStateMachine machine;
  std::vector<int> states = run(machine, {{G, S}, {G, S}, {S, S}, {G, S}, {G, S}, {S, S}});
  EXPECT_EQ(states, (std::vector<int>{2, 2, 3, 3, 3, 3}));
  EXPECT_EQ(machine.active_leg(), 1);
  EXPECT_EQ(machine.stance_count(0), 1);
}

// Raw-bit chatter (one missing step about twice a second, SPEC section 2) is
// ridden over by the contact filter, so the machine sees one stance.
TEST(LegStateMachine, FilteredChatterGivesOneStance) {
  const double step = 0.004, cutoff = 2 * 3.141592653589793 * 50, threshold = 0.2;
  ContactPhaseFilter first(cutoff, step, threshold), second(cutoff, step, threshold);
  LegStateMachine machine;
  // 10 steps of flight, 25 on the ground with a one-step dropout, 10 of flight.
  std::string raw = std::string(10, '0') + std::string(12, '1') + "0" + std::string(12, '1') +
                    std::string(10, '0');
  std::vector<int> states;
  for (char bit : raw) {
    first.update(bit == '1');
    second.update(false);
    machine.update(first.phase(), second.phase());
    states.push_back(machine.state_number());
  }
  EXPECT_EQ(machine.stance_count(0), 1);
  EXPECT_EQ(machine.state_number(), 3);
  int changes = 0;
  for (size_t i = 1; i < states.size(); ++i) changes += states[i] != states[i - 1];
  EXPECT_EQ(changes, 2);  // 1 -> 2 at touchdown, 2 -> 3 at liftoff, nothing at the dropout
}

}  // namespace
}  // namespace hopsim
