#include "hopsim/study/case_run.hpp"

#include <cmath>
#include <cstdint>
#include <numbers>
#include <utility>

#include "hopsim/run/run.hpp"
#include "hopsim/study/study_measures.hpp"

namespace hopsim {

double achieved_speed(const Summary& summary, const CaseCommand& command, int dim) {
  const double along_x = summary.number("speed_x_mean_mps");
  if (dim != 3) return along_x;  // 2D runs along x alone
  const double heading = command.heading_deg * std::numbers::pi / 180;
  return std::cos(heading) * along_x + std::sin(heading) * summary.number("speed_y_mean_mps");
}

Push study_push(const CaseCommand& command, int dim, double duration_s, int seed) {
  const double direction = command.push_direction_deg * std::numbers::pi / 180;
  const double force = command.push_impulse_ns / kStudyPushDuration;
  return {study_push_time(duration_s, seed),
          Vec3(force * std::cos(direction), dim == 3 ? force * std::sin(direction) : 0.0, 0), kStudyPushDuration};
}

Summary run_study_case(const Study& study, size_t case_index, int seed) {
  const RobotSpec& spec = study.specs.at(case_index);
  const CaseCommand& command = study.cases.at(case_index).command;
  RunRequest request;
  // Without command keys, as the executables do by default: forward at the
  // file's top speed (the thesis's P_des far ahead).
  request.command.velocity = {command.speed_mps, 0};
  request.command.heading = command.heading_deg * std::numbers::pi / 180;
  if (seed > 0) request.initial = perturbed_start(spec.dim, static_cast<std::uint64_t>(seed), study.perturb_amplitude);
  request.gait = study.gait;
  request.duration_s = study.duration_s;
  request.terrain = study.terrains.at(case_index);
  if (command.push_impulse_ns > 0) request.pushes.push_back(study_push(command, spec.dim, study.duration_s, seed));
  StudyMeasures measures(spec, study.duration_s / 2);
  RunOutcome outcome = run_simulation(spec, request, &measures);
  measures.add_to(outcome.summary);
  if (study.sets_command) outcome.summary.set(kAchievedSpeedKey, achieved_speed(outcome.summary, command, spec.dim));
  return std::move(outcome.summary);
}

}  // namespace hopsim
