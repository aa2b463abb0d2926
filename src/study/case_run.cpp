#include "hopsim/study/case_run.hpp"

#include <cstdint>
#include <utility>

#include "hopsim/run/run.hpp"
#include "hopsim/study/study_measures.hpp"

namespace hopsim {

Summary run_study_case(const Study& study, size_t case_index, int seed) {
  const RobotSpec& spec = study.specs.at(case_index);
  RunRequest request;
  // As the executables do by default: run forward at the file's top speed (the thesis's P_des far ahead).
  request.command.velocity = {spec.controller.max_speed, 0};
  if (seed > 0) request.initial = perturbed_start(spec.dim, static_cast<std::uint64_t>(seed), study.perturb_amplitude);
  request.gait = study.gait;
  request.duration_s = study.duration_s;
  StudyMeasures measures(spec, study.duration_s / 2);
  RunOutcome outcome = run_simulation(spec, request, &measures);
  measures.add_to(outcome.summary);
  return std::move(outcome.summary);
}

}  // namespace hopsim
