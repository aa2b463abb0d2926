// What the study unit tests share: small studies written inline and runs
// made by hand (no simulation), so a table, a report or a merge can be
// checked against values chosen to meet or miss each condition.
#pragma once

#include <cmath>
#include <string>

#include "hopsim/run/summary.hpp"
#include "hopsim/study/study.hpp"
#include "hopsim/study/study_measures.hpp"

namespace hopsim::test {

// Two cases of the 2D monopod, one parameter; ensembles of `perturb` runs when > 0.
inline Study two_cases(int perturb = 0) {
  return parse_study("[study]\nprogram = \"monopod\"\nduration_s = 4.0\nperturb = " + std::to_string(perturb) +
                         "\nperturb_amplitude = 0.02\n"
                         "[[case]]\nid = \"soft\"\ncontroller.ks = 2000.0\n"
                         "[[case]]\nid = \"stiff\"\ncontroller.ks = 3000.0\n",
                     "inline.toml");
}

// A run of the study's first case as a summary, made by hand: the conditions
// of thesis 3.1 met, apart from what is asked (a fall, a pitch, no hop).
inline Summary run(const Study& study, bool fell = false, double pitch_mean_deg = 0, bool hops = true) {
  const RobotSpec& spec = study.specs.front();
  const double reach = foot_reach(spec);
  const StabilityLimits& l = study.limits;
  // In the band: half way between its ends; no hop: the foot tip at the ground at the apex.
  const double clearance = hops ? reach * (l.clearance_min_fraction + l.clearance_max_fraction) / 2 : 0;
  Summary s;
  s.set("robot", spec.name);
  s.set("dim", 2L);
  s.set("gait", SummaryValue());
  s.set("duration_s", study.duration_s);
  s.set("step_s", spec.sim.step);
  s.set("steps", 4000L);
  s.set("fell", fell);
  s.set("fall_time_s", fell ? SummaryValue(2.5) : SummaryValue());
  s.set("apex_median_m", reach + clearance);
  s.set("pitch_mean_deg", pitch_mean_deg);
  s.set("pitch_rms_deg", l.pitch_rms_max_deg / 2);
  s.set("wall_s", 0.125);
  s.set("apex_clearance_m", clearance);
  s.set("placement_error_m", l.placement_error_max_fraction * reach / 2);
  s.set("leg_settle_s", 0.2);
  return s;
}

}  // namespace hopsim::test
