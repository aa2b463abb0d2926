// One simulation of a study: a case, unperturbed or from a perturbed start,
// with what the study measures beyond the run summary.
#pragma once

#include <cstddef>

#include "hopsim/run/push.hpp"
#include "hopsim/run/summary.hpp"
#include "hopsim/study/study.hpp"

namespace hopsim {

// m/s, the run's mean speed over the second half along the commanded
// direction (the heading's in 3D): a study that sets a command key has it.
inline constexpr const char* kAchievedSpeedKey = "achieved_speed_mps";

// From a summary's speed_x_mean_mps and speed_y_mean_mps.
double achieved_speed(const Summary& summary, const CaseCommand& command, int dim);

// The push a case's run gets from seed N (when its push_impulse_ns > 0):
// the impulse over kStudyPushDuration at study_push_time, horizontal in the
// case's direction (2D: no y).
Push study_push(const CaseCommand& command, int dim, double duration_s, int seed);

// Seed 0: the unperturbed start; seed N > 0: body rates perturbed by up to
// the study's amplitude, drawn from seed N. The summary has the
// StudyMeasures keys added, and kAchievedSpeedKey when the study sets a
// command key.
Summary run_study_case(const Study& study, size_t case_index, int seed);

}  // namespace hopsim
