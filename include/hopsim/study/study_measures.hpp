// What a study measures beyond the run summary, and the three stability
// conditions of thesis 3.1 made measurable:
//   pitch_ok      pitch near 0: |pitch_mean_deg| and pitch_rms_deg under bounds;
//   hop_ok        hop height leaves the leg room to swing: the foot's clearance
//                 at the apex (apex_median_m minus the hip-to-foot-tip reach
//                 with the slider at its upper stop) inside a band;
//   placement_ok  the foot lands near the neutral point: median over
//                 touchdowns of |(foot x - body x) at touchdown - v_x*Tg/2|,
//                 with v_x the body speed at touchdown and Tg that stance's
//                 measured length, under a bound.
// All over the second half of the run, as the summary's statistics.
#pragma once

#include <string>
#include <vector>

#include "hopsim/run/simulation.hpp"
#include "hopsim/study/study.hpp"
#include "hopsim/run/summary.hpp"

namespace hopsim {

StabilityLimits default_stability_limits();

// m, hip to foot tip with the slider at its upper stop (the leg fully out).
double foot_reach(const RobotSpec& spec);

// Watches touchdowns and flights of every foot (x axis; the hip's first axis).
class StudyMeasures final : public StepObserver {
 public:
  StudyMeasures(const RobotSpec& spec, double window_start_s);
  void on_step(const Simulation& sim) override;
  // Adds apex_clearance_m, placement_error_m, leg_settle_s (NaN when unmeasured).
  void add_to(Summary& summary) const;

 private:
  struct FootState {
    int slider = 0;  // the model's body index of this foot's slider
    bool in_stance = false;
    double touchdown_t = 0, touchdown_offset = 0, touchdown_speed = 0;
    bool in_flight = false, settled = false;
    double liftoff_t = 0;
  };
  const RobotSpec& spec_;
  double window_start_;
  std::vector<FootState> feet_;
  std::vector<double> placement_errors_;  // m
  std::vector<double> settle_times_;      // s
};

struct StabilityConditions {
  bool pitch_ok = false;
  bool hop_ok = false;
  bool placement_ok = false;
};

// From a summary holding the StudyMeasures keys; NaN measures fail.
StabilityConditions evaluate_conditions(const Summary& summary, const StabilityLimits& limits, const RobotSpec& spec);

// The definitions above with the thresholds filled in, for --help and the tables.
std::string condition_definitions(const StabilityLimits& limits);

}  // namespace hopsim
