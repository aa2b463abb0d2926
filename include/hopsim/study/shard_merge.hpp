// Shards of one study (hopsweep --shard K/N, run anywhere) merged into the
// one CSV an unsharded run writes.
#pragma once

#include <string>
#include <vector>

#include "hopsim/study/study.hpp"
#include "hopsim/study/study_runner.hpp"

namespace hopsim {

// Merges shard CSVs into out_path in case order. Rows of one case in two
// shards must agree apart from timing columns. With a study, also checks every
// case is there and writes the Markdown table and map. Throws InputError
// naming the shard when shards disagree or are not hopsweep CSVs.
SweepResult merge_sweeps(const std::string& out_path, const std::vector<std::string>& shard_paths, const Study* study);

}  // namespace hopsim
