// A run on a terrain: how far it got and where its feet landed (no foot may
// land in a gap, issue 14 item 5).
#pragma once

#include "hopsim/run/simulation.hpp"
#include "hopsim/run/summary.hpp"

namespace hopsim {

class TerrainStatistics final : public StepObserver {
 public:
  void on_step(const Simulation& sim) override;
  // terrain (the file), x_end_m (the body's last x), touchdowns and
  // touchdowns_in_gaps (feet that landed over a gap), ground_end_m (the
  // ground's height under the body at the end).
  void add_to(Summary& summary, const Simulation& sim) const;

 private:
  long touchdowns_ = 0, touchdowns_in_gaps_ = 0;
};

}  // namespace hopsim
