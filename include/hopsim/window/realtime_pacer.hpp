// Paces simulated time against the wall clock: when each state is due, and
// whether the machine keeps up. Pure arithmetic: the caller passes the wall
// time (s, any monotonic origin), so it is testable without sleeping.
#pragma once

namespace hopsim {

class RealtimePacer {
 public:
  // factor: simulated seconds per wall second, > 0.
  explicit RealtimePacer(double factor);

  // From now on simulated time sim_t is due at wall time wall_s (after a
  // start, a restart, a pause or a change of factor).
  void anchor(double sim_t, double wall_s);
  void set_factor(double factor, double sim_t, double wall_s);
  double factor() const { return factor_; }

  // Wall time (s) at which simulated time sim_t is due.
  double due_at(double sim_t) const { return anchor_wall_ + (sim_t - anchor_sim_) / factor_; }

  // Called with each state reached. Returns true when the state is later than
  // kMaxLag behind its due time: the schedule then restarts from here instead
  // of racing to catch up, and the machine counts as not keeping up.
  bool note_state(double sim_t, double wall_s);

  // Simulated seconds per wall second over the last measured interval (at
  // least kMeasureInterval of wall time); the target factor until measured.
  double achieved_factor() const { return achieved_; }
  // Whether the last interval ran below 95 % of the target factor.
  bool falling_behind() const { return achieved_ < 0.95 * factor_; }

  static constexpr double kMaxLag = 0.1;            // s of wall time
  static constexpr double kMeasureInterval = 0.5;   // s of wall time

 private:
  double factor_;
  double anchor_sim_ = 0;    // s
  double anchor_wall_ = 0;   // s
  double measure_sim_ = 0;   // s, simulated time at the start of the interval
  double measure_wall_ = 0;  // s
  double achieved_;
};

}  // namespace hopsim
