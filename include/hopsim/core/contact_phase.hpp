// A foot's phase from its raw contact bit: low-pass filtered and thresholded,
// because the raw bit drops out for single steps while the foot stands
// (SPEC section 2, contact chatter).
#pragma once

#include "hopsim/core/filters.hpp"

namespace hopsim {

enum class Phase { Sky, Ground };

struct PhaseEdge {
  bool touchdown = false;  // Sky -> Ground this step
  bool liftoff = false;    // Ground -> Sky this step
};

class ContactPhaseFilter {
 public:
  ContactPhaseFilter(double cutoff_rad_per_s, double step_s, double threshold);
  PhaseEdge update(bool raw_contact);
  Phase phase() const { return phase_; }
  double filtered() const { return flag_.value(); }  // 0..1

 private:
  LowPassFilter flag_;
  double threshold_;
  Phase phase_ = Phase::Sky;
};

// Tg of eq. 2.1: the length of the last stance, from the filtered phase's edges.
class GroundTimeMeter {
 public:
  explicit GroundTimeMeter(double initial_ground_time_s) : ground_time_(initial_ground_time_s) {}
  void update(const PhaseEdge& edge, double time_s);
  double ground_time() const { return ground_time_; }  // s

 private:
  double ground_time_;
  double touchdown_time_ = 0;
  bool touched_down_ = false;
};

}  // namespace hopsim
