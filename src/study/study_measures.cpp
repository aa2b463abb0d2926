#include "hopsim/study/study_measures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

namespace hopsim {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kSettleBandRad = 2 * std::numbers::pi / 180;  // thesis 3.2 items 2-3: "within 2 degrees"

double median(std::vector<double> values) {
  if (values.empty()) return kNaN;
  std::sort(values.begin(), values.end());
  const size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

}  // namespace

StabilityLimits default_stability_limits() {
  StabilityLimits l;
  // Pitch near 0: a mean lean of a few degrees is how the stance law holds
  // speed (the default monopod leans back 3-4 deg, rms 3-4 deg); more than 5
  // deg mean or 8 deg rms is a body that wanders.
  l.pitch_mean_max_deg = 5;
  l.pitch_rms_max_deg = 8;
  // Room to swing, in shares of the leg's reach r (0.50 m for the monopod):
  // the foot passes under the hip near the apex, so it must clear the ground
  // there by a tenth of r (it sags with pitch and the filtered lift-off comes
  // late); a flight higher than 0.6 r lands with touchdown speeds the
  // 30-degree leg cannot place for.
  l.clearance_min_fraction = 0.1;
  l.clearance_max_fraction = 0.6;
  // Near the neutral point: within a tenth of r. Steady hopping lands within
  // 0.5-1 % of r; runs at the edge of the stable region drift to 10-20 %.
  l.placement_error_max_fraction = 0.1;
  return l;
}

double foot_reach(const RobotSpec& spec) { return spec.foot_reach(spec.slider.upper_stop); }

StudyMeasures::StudyMeasures(const RobotSpec& spec, double window_start_s)
    : spec_(spec), window_start_(window_start_s), feet_(static_cast<size_t>(spec.leg_count())) {
  const std::vector<ModelBody> bodies = model_bodies(spec.leg_count());
  for (int i = 0; i < spec.leg_count(); ++i) feet_[static_cast<size_t>(i)].slider = body_index(bodies, BodyRole::Slider, i);
}

void StudyMeasures::on_step(const Simulation& sim) {
  const Estimate& e = sim.estimate();
  const ControllerTrace& trace = sim.trace();
  const double t = e.time;
  const int axis_count = spec_.dim == 3 ? 2 : 1;
  BodyPoses poses;
  bool have_poses = false;
  for (int i = 0; i < spec_.leg_count(); ++i) {
    const LegEstimate& leg = e.legs[i];
    FootState& foot = feet_[static_cast<size_t>(i)];
    if (leg.edge.touchdown) {
      if (foot.in_flight && !foot.settled && foot.liftoff_t >= window_start_ - 1e-9)
        settle_times_.push_back(t - foot.liftoff_t);  // never within the band: the whole flight
      foot.in_flight = false;
      if (!have_poses) poses = sim.poses(), have_poses = true;
      foot.in_stance = true;
      foot.touchdown_t = t;
      foot.touchdown_offset = spec_.foot_tip(poses.poses[static_cast<size_t>(foot.slider)])[0] - e.position[0];
      foot.touchdown_speed = e.velocity[0];
    } else if (leg.edge.liftoff) {
      if (foot.in_stance && foot.touchdown_t >= window_start_ - 1e-9) {
        const double stance = t - foot.touchdown_t;
        placement_errors_.push_back(std::abs(foot.touchdown_offset - foot.touchdown_speed * stance / 2));
      }
      foot.in_stance = false;
      foot.in_flight = true;
      foot.settled = false;
      foot.liftoff_t = t;
    }
    if (foot.in_flight && !foot.settled) {
      double error = 0;
      for (int a = 0; a < axis_count; ++a)
        error = std::max(error, std::abs(leg.hip_angle[a] - trace.legs[i].hip_angle_desired[a]));
      if (error < kSettleBandRad) {
        foot.settled = true;
        if (foot.liftoff_t >= window_start_ - 1e-9) settle_times_.push_back(t - foot.liftoff_t);
      }
    }
  }
}

void StudyMeasures::add_to(Summary& summary) const {
  summary.set("apex_clearance_m", summary.number("apex_median_m") - foot_reach(spec_));
  summary.set("placement_error_m", median(placement_errors_));
  summary.set("leg_settle_s", median(settle_times_));
}

StabilityConditions evaluate_conditions(const Summary& s, const StabilityLimits& l, const RobotSpec& spec) {
  StabilityConditions c;
  // Comparisons with NaN are false: an unmeasured condition fails.
  c.pitch_ok =
      std::abs(s.number("pitch_mean_deg")) <= l.pitch_mean_max_deg && s.number("pitch_rms_deg") <= l.pitch_rms_max_deg;
  const double clearance = s.number("apex_clearance_m");
  const double reach = foot_reach(spec);
  c.hop_ok = clearance >= l.clearance_min_fraction * reach && clearance <= l.clearance_max_fraction * reach;
  c.placement_ok = s.number("placement_error_m") <= l.placement_error_max_fraction * reach;
  return c;
}

std::string condition_definitions(const StabilityLimits& l) {
  char text[2048];
  std::snprintf(text, sizeof text,
                "Stability conditions (thesis 3.1), over the second half of each run:\n"
                "  pitch_ok      |pitch_mean_deg| <= %g and pitch_rms_deg <= %g (pitch near 0).\n"
                "  hop_ok        apex_clearance_m in [%g, %g] x reach: the foot tip's height at the\n"
                "                apex, apex_median_m minus the reach (hip to foot tip with the slider at\n"
                "                its upper stop: slider.offset + upper_stop + length/2 + radius; 0.50 m\n"
                "                for the monopod), so the swinging leg clears the ground but the hop\n"
                "                does not grow so high that pitch wanders.\n"
                "  placement_ok  placement_error_m <= %g x reach: the median over touchdowns of\n"
                "                |(foot tip x - body x) at touchdown - v_x*Tg/2|, v_x the body speed\n"
                "                at touchdown, Tg that stance's length (the neutral point).\n"
                "  leg_settle_s  (measured, no condition) median time from lift-off until the hip angle\n"
                "                is within 2 deg of the flight servo's target (the whole flight if never).\n"
                "  verdict       stable when no run fell (body below the fall height, |pitch| or |roll|\n"
                "                past 45 deg, or NaN); fell otherwise. Conditions are reported beside it.\n"
                "  A study file's [conditions] table may change the thresholds: pitch_mean_max_deg,\n"
                "  pitch_rms_max_deg, clearance_min_fraction, clearance_max_fraction,\n"
                "  placement_error_max_fraction.\n",
                l.pitch_mean_max_deg, l.pitch_rms_max_deg, l.clearance_min_fraction, l.clearance_max_fraction,
                l.placement_error_max_fraction);
  return text;
}

}  // namespace hopsim
