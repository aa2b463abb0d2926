#include "hopsim/core/contact_phase.hpp"

namespace hopsim {

ContactPhaseFilter::ContactPhaseFilter(double cutoff_rad_per_s, double step_s, double threshold)
    : flag_(cutoff_rad_per_s, step_s), threshold_(threshold) {}

PhaseEdge ContactPhaseFilter::update(bool raw_contact) {
  double value = flag_.update(raw_contact ? 1.0 : 0.0);
  Phase next = value >= threshold_ ? Phase::Ground : Phase::Sky;
  PhaseEdge edge{phase_ == Phase::Sky && next == Phase::Ground,
                 phase_ == Phase::Ground && next == Phase::Sky};
  phase_ = next;
  return edge;
}

void GroundTimeMeter::update(const PhaseEdge& edge, double time_s) {
  if (edge.touchdown) {
    touchdown_time_ = time_s;
    touched_down_ = true;
  }
  if (edge.liftoff && touched_down_) ground_time_ = time_s - touchdown_time_;
}

}  // namespace hopsim
