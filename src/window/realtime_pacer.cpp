#include "hopsim/window/realtime_pacer.hpp"

namespace hopsim {

RealtimePacer::RealtimePacer(double factor) : factor_(factor), achieved_(factor) {}

void RealtimePacer::anchor(double sim_t, double wall_s) {
  anchor_sim_ = sim_t;
  anchor_wall_ = wall_s;
  measure_sim_ = sim_t;
  measure_wall_ = wall_s;
}

void RealtimePacer::set_factor(double factor, double sim_t, double wall_s) {
  factor_ = factor;
  achieved_ = factor;
  anchor(sim_t, wall_s);
}

bool RealtimePacer::note_state(double sim_t, double wall_s) {
  if (wall_s - measure_wall_ >= kMeasureInterval) {
    achieved_ = (sim_t - measure_sim_) / (wall_s - measure_wall_);
    measure_sim_ = sim_t;
    measure_wall_ = wall_s;
  }
  if (wall_s - due_at(sim_t) <= kMaxLag) return false;
  anchor_sim_ = sim_t;
  anchor_wall_ = wall_s;
  return true;
}

}  // namespace hopsim
