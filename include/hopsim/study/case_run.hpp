// One simulation of a study: a case, unperturbed or from a perturbed start,
// with what the study measures beyond the run summary.
#pragma once

#include <cstddef>

#include "hopsim/run/summary.hpp"
#include "hopsim/study/study.hpp"

namespace hopsim {

// Seed 0: the unperturbed start; seed N > 0: body rates perturbed by up to
// the study's amplitude, drawn from seed N. The summary has the
// StudyMeasures keys added.
Summary run_study_case(const Study& study, size_t case_index, int seed);

}  // namespace hopsim
