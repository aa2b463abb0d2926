// Gait switches of a run (issue 13 item 4): when each happened and how soon
// the new grouping held. A grouping is established once the gait's groups
// have each stood once in turn (alternating) with the feet of every group
// landing within kGroupTouchdownSpread steps of each other.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "hopsim/run/simulation.hpp"
#include "hopsim/run/summary.hpp"

namespace hopsim {

// Steps between the first and the last foot of a group to land in one
// stance (issue 13: "feet of a group landing within 2 steps of each other").
inline constexpr long kGroupTouchdownSpread = 2;

struct GaitTransition {
  double at_s = 0;  // s, the step the new gait took over
  std::string from, to;
  double established_s = -1;  // s after at_s; -1 while not established
  long stances = 0;           // stances of the new gait until established (or so far)
};

class GaitStatistics final : public StepObserver {
 public:
  explicit GaitStatistics(double step_s) : step_s_(step_s) {}
  void on_step(const Simulation& sim) override;
  const std::vector<GaitTransition>& transitions() const { return transitions_; }
  // gait_transitions, gait_end, gait_established_max_s (null when one never
  // held) and per transition n (from 1) gait_transition_n_at_s,
  // gait_transition_n ("trot>pace"), gait_transition_n_established_s,
  // gait_transition_n_stances.
  void add_to(Summary& summary) const;

 private:
  struct GroupStance {
    bool open = false;
    std::array<long, kMaxLegs> first_touch{};  // step of each leg's first contact in this stance, -1: none yet
  };
  struct ClosedStance {
    int group = 0;
    long touchdown_step = 0;
    bool together = false;  // every foot landed, within the spread
  };
  void start_gait(int gait);
  void on_close(int group, const GroupStance& stance, long step);

  double step_s_;
  int gait_ = -2;  // the gait in force (index in gaits()); -2 before the first step
  std::vector<std::vector<int>> groups_;
  std::vector<GroupStance> open_;
  std::vector<ClosedStance> last_stances_;  // since the switch, at most one per group
  std::vector<GaitTransition> transitions_;
  long switch_step_ = 0;
};

}  // namespace hopsim
