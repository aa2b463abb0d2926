#include "hopsim/run/gait_statistics.hpp"

#include <algorithm>
#include <limits>

#include "hopsim/spec/gait.hpp"

namespace hopsim {

void GaitStatistics::start_gait(int gait) {
  gait_ = gait;
  groups_ = gait >= 0 ? gaits().at(static_cast<size_t>(gait)).groups : std::vector<std::vector<int>>{};
  open_.assign(groups_.size(), GroupStance{});
  last_stances_.clear();
}

void GaitStatistics::on_step(const Simulation& sim) {
  const int gait = sim.trace().gait;
  const long step = sim.steps();
  if (gait < 0 && gait_ >= 0) return;  // the step it fell: no controller ran
  if (gait != gait_) {
    if (gait_ >= 0 && gait >= 0) {
      transitions_.push_back({sim.time(), gaits()[static_cast<size_t>(gait_)].name,
                              gaits()[static_cast<size_t>(gait)].name});
      switch_step_ = step;
    }
    start_gait(gait);
  }
  const Estimate& e = sim.estimate();
  for (size_t g = 0; g < groups_.size(); ++g) {
    GroupStance& stance = open_[g];
    // A group stands while any of its feet does (filtered phases, as the
    // estimator's virtual legs); its feet's landings are their first raw contacts.
    bool ground = false;
    for (int leg : groups_[g]) ground = ground || e.legs[leg].phase == Phase::Ground;
    if (!stance.open && ground) {
      stance.open = true;
      stance.first_touch.fill(-1);
    }
    if (!stance.open) continue;
    for (int leg : groups_[g])
      if (stance.first_touch[leg] < 0 && sim.sensors().legs[leg].foot_contact) stance.first_touch[leg] = step;
    if (!ground) {
      stance.open = false;
      on_close(static_cast<int>(g), stance, step);
    }
  }
}

void GaitStatistics::on_close(int group, const GroupStance& stance, long step) {
  ClosedStance closed{group, step, true};
  long first = std::numeric_limits<long>::max(), last = -1;
  for (int leg : groups_[group]) {
    const long touch = stance.first_touch[leg];
    if (touch < 0) closed.together = false;
    first = std::min(first, touch < 0 ? step : touch);
    last = std::max(last, touch);
  }
  closed.touchdown_step = first;
  closed.together = closed.together && last - first <= kGroupTouchdownSpread;
  if (transitions_.empty() || transitions_.back().established_s >= 0) return;  // nothing to establish
  GaitTransition& transition = transitions_.back();
  ++transition.stances;
  // The last stances, one per group, each together and each after another
  // group's: only the last n are kept (nothing grows with the run).
  const size_t n = groups_.size();
  if (last_stances_.size() == n) last_stances_.erase(last_stances_.begin());
  last_stances_.push_back(closed);
  if (last_stances_.size() < n) return;
  for (size_t i = 0; i < n; ++i) {
    if (!last_stances_[i].together) return;
    if (i > 0 && last_stances_[i].group == last_stances_[i - 1].group) return;
  }
  transition.established_s = static_cast<double>(last_stances_.front().touchdown_step - switch_step_) * step_s_;
}

void GaitStatistics::add_to(Summary& summary) const {
  summary.set("gait_transitions", static_cast<long>(transitions_.size()));
  summary.set("gait_end", gait_ >= 0 ? SummaryValue(gaits()[static_cast<size_t>(gait_)].name) : SummaryValue{});
  double slowest = 0;
  bool all = true;
  for (const GaitTransition& t : transitions_) {
    all = all && t.established_s >= 0;
    slowest = std::max(slowest, t.established_s);
  }
  summary.set("gait_established_max_s",
              transitions_.empty() || !all ? SummaryValue{} : SummaryValue(slowest));
  for (size_t i = 0; i < transitions_.size(); ++i) {
    const GaitTransition& t = transitions_[i];
    const std::string key = "gait_transition_" + std::to_string(i + 1);
    summary.set(key, t.from + ">" + t.to);
    summary.set(key + "_at_s", t.at_s);
    summary.set(key + "_established_s", t.established_s >= 0 ? SummaryValue(t.established_s) : SummaryValue{});
    summary.set(key + "_stances", t.stances);
  }
}

}  // namespace hopsim
