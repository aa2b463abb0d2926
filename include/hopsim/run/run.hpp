// One complete run, from a spec and a command to its summary: what the robot
// executables and hopsweep share.
#pragma once

#include <csignal>
#include <optional>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "hopsim/run/command_schedule.hpp"
#include "hopsim/run/simulation.hpp"
#include "hopsim/run/summary.hpp"

namespace hopsim {

struct RunRequest {
  MotionCommand command;    // from the start
  CommandSchedule schedule;  // timed commands that replace it (may be empty)
  std::vector<Push> pushes;  // besides the schedule's
  InitialConditions initial;
  std::string gait;         // quadruped only; empty otherwise
  std::shared_ptr<const Terrain> terrain;  // the ground; null: the plane z = 0
  bool plan_footholds = false;  // the robot is told the terrain (Simulation::plan_footholds)
  double duration_s = 10;   // planned; statistics cover its second half
};

struct RunOutcome {
  Summary summary;
  bool interrupted = false;  // a stop signal ended it early; summary is partial
  double simulated_s = 0;
};

// Steps until the duration, a fall, or *stop becomes non-zero. The extra
// observer (telemetry, frames) sees every step after the statistics do.
RunOutcome run_simulation(const RobotSpec& spec, const RunRequest& request, StepObserver* extra = nullptr,
                          const volatile std::sig_atomic_t* stop = nullptr);
// The same, stopping when stop_requested() says so between steps (a signal
// or an interactive window's quit or restart).
// live_command, asked before each step (after the schedule), may hand the
// run a new command (the window's command keys).
// live_push, asked likewise, may start a push now (the window's p);
// live_gait may ask for a gait switch (the window's 1-3; Simulation::request_gait).
RunOutcome run_simulation(const RobotSpec& spec, const RunRequest& request, StepObserver* extra,
                          const std::function<bool()>& stop_requested,
                          const std::function<std::optional<MotionCommand>()>& live_command = {},
                          const std::function<std::optional<Push>()>& live_push = {},
                          const std::function<std::optional<std::string>()>& live_gait = {});

// Small seeded random spin of the resting start: uniform in +-amplitude
// (rad/s) about y only for planar robots, about all three axes in 3D.
InitialConditions perturbed_start(int dim, std::uint64_t seed, double amplitude);

}  // namespace hopsim
