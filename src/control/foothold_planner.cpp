#include "hopsim/control/foothold_planner.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <limits>

namespace hopsim {

bool FootholdMap::clear(double x) const {
  // The first span ending after x is the only one that can hold it.
  const auto span = std::lower_bound(forbidden.begin(), forbidden.end(), x,
                                     [](const ForbiddenSpan& s, double value) { return s.to_x <= value; });
  return span == forbidden.end() || x <= span->from_x;
}

double FootholdMap::clearance(double x) const {
  const auto next = std::lower_bound(forbidden.begin(), forbidden.end(), x,
                                     [](const ForbiddenSpan& s, double value) { return s.to_x <= value; });
  double distance = std::numeric_limits<double>::infinity();
  if (next != forbidden.end()) distance = std::max(0.0, next->from_x - x);
  if (next != forbidden.begin()) distance = std::min(distance, x - std::prev(next)->to_x);
  return distance;
}

std::vector<ForbiddenSpan> widened_spans(std::vector<ForbiddenSpan> spans, double margin) {
  for (ForbiddenSpan& span : spans) {
    span.from_x -= margin;
    span.to_x += margin;
  }
  std::sort(spans.begin(), spans.end(), [](const ForbiddenSpan& a, const ForbiddenSpan& b) { return a.from_x < b.from_x; });
  std::vector<ForbiddenSpan> merged;
  for (const ForbiddenSpan& span : spans) {
    if (!merged.empty() && span.from_x <= merged.back().to_x)
      merged.back().to_x = std::max(merged.back().to_x, span.to_x);
    else
      merged.push_back(span);
  }
  return merged;
}

namespace {

// (m/s)^2 per m^2 of a foothold's shortfall of comfort, at every depth:
// 5 cm short costs as much as a speed offset of 0.25 m/s now.
constexpr double kComfortWeight = 25;

struct Plan {
  int clear_footholds = 0;  // consecutive, from this flight's
  double cost = 0;          // weighted sum of squared offsets
  double first_offset = 0;  // m/s
  std::array<PlannedHop, kMaxFootholdHorizon> hops{};  // from this depth on
};

bool better(const Plan& a, const Plan& b) {
  if (a.clear_footholds != b.clear_footholds) return a.clear_footholds > b.clear_footholds;
  if (a.cost != b.cost) return a.cost < b.cost;
  return std::abs(a.first_offset) < std::abs(b.first_offset);  // ties: the gentler
}

// Hop `depth` of the horizon: the centre of mass is at touchdown_x moving at
// speed when the foot lands, at foot_x with no offset. best_from returns the
// best continuation from here (its first_offset this hop's).
struct Search {
  const FootholdMap& map;
  double speed_desired;
  const HopModel& model;
  const FootholdPlanLimits& limits;
  double nominal_offset;  // m, foot_x - touchdown_x of this flight: the placement's own offset
  double nominal_speed;   // m/s, this flight's: the speed nominal_offset is placed at

  Plan best_from(double touchdown_x, double foot_x, double speed, int depth, double weight) const {
    Plan best{-1, 0, 0, {}};  // none yet
    for (int c = 0; c < limits.choices; ++c) {
      // Evenly over [-max, max], the middle choice exactly 0.
      const double offset =
          limits.choices == 1 ? 0 : limits.max_offset * (2 * c - (limits.choices - 1)) / (limits.choices - 1);
      // The command itself is always a choice: the planner changes nothing
      // where nothing is at risk, even while the robot is far from its command.
      if (offset != 0 && std::abs(speed_desired + offset - speed) > limits.max_change + 1e-9) continue;
      const double foot = foot_x - model.k6 * offset;
      Plan plan{0, weight * offset * offset, offset, {}};
      plan.hops[0] = {foot, speed_desired + offset};
      if (map.clear(foot)) {
        plan.clear_footholds = 1;
        const double shortfall = std::max(0.0, limits.comfort - map.clearance(foot));
        plan.cost += kComfortWeight * shortfall * shortfall;
        if (depth + 1 < limits.horizon) {
          // The stance carries the centre of mass from this touchdown at about the mean
          // of the speeds before and after it; then the flight, at the new one.
          const double next_speed = speed_desired + offset;
          const double liftoff_x = touchdown_x + model.stance_time * (speed + next_speed) / 2;
          const double next_touchdown = liftoff_x + model.flight_time * next_speed + model.flight_shift;
          const double next_foot = next_touchdown + nominal_offset + model.offset_per_speed * (next_speed - nominal_speed);
          const Plan rest = best_from(next_touchdown, next_foot, next_speed, depth + 1, weight / 2);
          plan.clear_footholds += rest.clear_footholds;
          plan.cost += rest.cost;
          std::copy(rest.hops.begin(), rest.hops.end() - 1, plan.hops.begin() + 1);
        }
      }
      if (best.clear_footholds < 0 || better(plan, best)) best = plan;
    }
    return best;
  }
};

}  // namespace

FootholdPlan plan_footholds(const FootholdMap& map, const FlightPrediction& flight, double speed_desired,
                            const HopModel& model, const FootholdPlanLimits& limits) {
  FootholdPlan result;
  if (map.forbidden.empty() || limits.choices < 1 || limits.horizon < 1) return result;
  FootholdPlanLimits bounded = limits;
  bounded.horizon = std::min(limits.horizon, kMaxFootholdHorizon);
  const Search search{map, speed_desired, model, bounded, flight.foot_x - flight.touchdown_x, flight.speed};
  const Plan best = search.best_from(flight.touchdown_x, flight.foot_x, flight.speed, 0, 1);
  result.speed_offset = best.first_offset;
  result.clear_footholds = best.clear_footholds;
  result.hops.assign(best.hops.begin(), best.hops.begin() + bounded.horizon);
  return result;
}

}  // namespace hopsim
