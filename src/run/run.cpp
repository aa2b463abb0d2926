#include "hopsim/run/run.hpp"

#include <chrono>
#include <cmath>
#include <initializer_list>
#include <optional>
#include <random>
#include <vector>

#include "hopsim/core/random.hpp"
#include "hopsim/run/command_statistics.hpp"
#include "hopsim/run/gait_statistics.hpp"
#include "hopsim/run/run_statistics.hpp"
#include "hopsim/run/terrain_statistics.hpp"

namespace hopsim {

namespace {

class Fanout final : public StepObserver {
 public:
  explicit Fanout(std::initializer_list<StepObserver*> observers) : observers_(observers) {}
  void on_step(const Simulation& sim) override {
    for (StepObserver* observer : observers_)
      if (observer) observer->on_step(sim);
  }

 private:
  std::vector<StepObserver*> observers_;
};

// Whether any command of the request runs in tracking mode.
bool tracks(const RobotSpec& spec, const RunRequest& request) {
  bool any = request.command.track.value_or(spec.controller.track);
  for (const TimedCommand& timed : request.schedule) any = any || timed.command.track.value_or(spec.controller.track);
  return any;
}

// Every waypoint of the request's paths, in order.
std::vector<Vec2> all_waypoints(const RunRequest& request) {
  std::vector<Vec2> points;
  const auto add = [&](const MotionCommand& c) {
    if (c.mode == MotionCommand::Mode::Path) points.insert(points.end(), c.waypoints.begin(), c.waypoints.end());
  };
  add(request.command);
  for (const TimedCommand& timed : request.schedule) add(timed.command);
  return points;
}


}  // namespace

RunOutcome run_simulation(const RobotSpec& spec, const RunRequest& request, StepObserver* extra,
                          const volatile std::sig_atomic_t* stop) {
  if (stop == nullptr) return run_simulation(spec, request, extra, std::function<bool()>{});
  return run_simulation(spec, request, extra, [stop] { return *stop != 0; });
}

RunOutcome run_simulation(const RobotSpec& spec, const RunRequest& request, StepObserver* extra,
                          const std::function<bool()>& stop_requested,
                          const std::function<std::optional<MotionCommand>()>& live_command,
                          const std::function<std::optional<Push>()>& live_push,
                          const std::function<std::optional<std::string>()>& live_gait) {
  Simulation sim(spec, request.command, request.initial, request.gait, request.terrain);
  if (request.plan_footholds) sim.plan_footholds();
  RunStatistics statistics(request.duration_s / 2, spec.leg_count());
  const bool tracking = tracks(spec, request);
  std::vector<Vec2> waypoints = all_waypoints(request);
  std::optional<CommandStatistics> command_statistics;
  if (tracking || !waypoints.empty())
    command_statistics.emplace(request.duration_s / 2, spec.sim.step, tracking, std::move(waypoints));
  std::optional<GaitStatistics> gait_statistics;
  if (!spec.gait.empty()) gait_statistics.emplace(spec.sim.step);
  std::optional<TerrainStatistics> terrain_statistics;
  if (request.terrain) terrain_statistics.emplace();
  Fanout observers({&statistics, command_statistics ? &*command_statistics : nullptr,
                    gait_statistics ? &*gait_statistics : nullptr,
                    terrain_statistics ? &*terrain_statistics : nullptr, extra});
  const long total_steps = std::lround(request.duration_s / spec.sim.step);
  RunOutcome outcome;
  const auto start = std::chrono::steady_clock::now();
  size_t commands_applied = 0;
  std::vector<Push> pushes = request.pushes;
  for (const TimedCommand& timed : request.schedule)
    if (timed.push) pushes.push_back(*timed.push);
  while (sim.steps() < total_steps) {
    if (stop_requested && stop_requested()) {
      outcome.interrupted = true;
      break;
    }
    const size_t started = commands_started(request.schedule, sim.steps(), spec.sim.step);
    if (started > commands_applied) {
      for (size_t i = commands_applied; i < started; ++i) {
        const TimedCommand& timed = request.schedule[i];
        if (timed.sets_command) sim.set_command(timed.command);
        if (!timed.gait.empty()) sim.request_gait(timed.gait);
      }
      commands_applied = started;
    }
    if (live_push)
      if (std::optional<Push> push = live_push()) {
        push->at_s = sim.time();
        pushes.push_back(*push);
      }
    if (!pushes.empty()) sim.set_push_force(push_force_at(pushes, sim.steps(), spec.sim.step));
    if (live_command)
      if (const std::optional<MotionCommand> command = live_command()) sim.set_command(*command);
    if (live_gait)
      if (const std::optional<std::string> gait = live_gait()) sim.request_gait(*gait);
    if (!sim.step(&observers)) break;
  }
  RunReport report;
  report.spec = &spec;
  if (!request.gait.empty()) report.gait = request.gait;
  report.duration_s = request.duration_s;
  report.steps = sim.steps();
  report.fall = sim.fall();
  report.metrics = statistics.metrics();
  report.controller_counts = sim.controller().summary_counts();
  report.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  outcome.summary = make_summary(report);
  if (command_statistics) command_statistics->add_to(outcome.summary);
  if (gait_statistics) gait_statistics->add_to(outcome.summary);
  if (terrain_statistics) terrain_statistics->add_to(outcome.summary, sim);
  outcome.simulated_s = sim.time();
  return outcome;
}

InitialConditions perturbed_start(int dim, std::uint64_t seed, double amplitude) {
  InitialConditions initial;
  std::mt19937_64 rng(seed);
  if (dim == 2) {
    initial.body_angular_velocity[1] = amplitude * symmetric_unit(rng);
  } else {
    for (double& w : initial.body_angular_velocity) w = amplitude * symmetric_unit(rng);
  }
  return initial;
}

}  // namespace hopsim
