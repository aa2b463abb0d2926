// A parameter study (thesis chapter 3; SPEC section 6): a base robot and
// either a list of named cases or a grid, each case a set of robot-file
// overrides validated exactly like --set. Loaded and validated whole before
// anything runs, so a bad study file writes nothing.
#pragma once

#include <string>
#include <vector>

#include "hopsim/spec/robot_spec.hpp"

namespace hopsim {

// Thresholds of the three stability conditions of thesis 3.1 (defaults in
// study_measures.hpp; a study file's [conditions] table may change them).
struct StabilityLimits {
  double pitch_mean_max_deg = 0;  // deg, |pitch_mean_deg| at most this
  double pitch_rms_max_deg = 0;   // deg, pitch_rms_deg at most this
  // The rest are fractions of the leg's reach (foot_reach(): hip to foot tip, leg out).
  double clearance_min_fraction = 0;        // foot clearance at apex at least this share
  double clearance_max_fraction = 0;        // foot clearance at apex at most this share
  double placement_error_max_fraction = 0;  // median |touchdown offset - neutral point| at most this share
};

struct StudyCase {
  std::string id;                             // unique, printable, no commas or quotes
  std::vector<Override> overrides;            // base overrides merged with the case's own (case wins)
  std::vector<std::string> parameter_values;  // TOML text the case runs with, one per Study::parameter_keys
};

struct GridAxis {
  std::string key;                  // robot-file key
  std::vector<std::string> values;  // TOML text of each value, in file order
};

struct Study {
  std::string source;   // the study file (for messages)
  std::string name;     // file stem, e.g. thesis_table_3_1
  std::string title;    // [study] title, may be empty
  std::string program;  // a registered robot (run/robot_registry.hpp): monopod | biped | quadruped
  int dim = 2;
  std::string gait;                         // quadruped only
  double duration_s = 10;                   // s, each run
  std::string robot_path;                   // base robot file
  std::string robot_text;                   // its contents, read once
  std::vector<std::string> parameter_keys;  // keys any case sets, robot-schema order: the parameter columns
  std::vector<GridAxis> axes;               // non-empty for a grid (schema order; the first axis varies slowest)
  std::vector<StudyCase> cases;
  int perturb_runs = 0;             // 0: one unperturbed run per case; N: seeds 1..N
  double perturb_amplitude = 0.01;  // rad/s
  StabilityLimits limits;
  std::vector<RobotSpec> specs;  // validated spec of each case, same order as cases

  bool is_grid() const { return !axes.empty(); }
};

// Loads and validates; throws InputError with one line naming the file, the
// key (or case) and what is allowed. A bare file name that does not exist
// is looked up in robots/studies/.
Study load_study(const std::string& path);
Study parse_study(const std::string& toml_text, const std::string& source_name,
                  const std::string& base_directory = ".");

// Command-line replacements of study settings; each throws InputError
// naming the option when the value is out of range.
void set_study_duration(Study& study, double duration_s);               // (0, 1e6] s
void set_study_perturbation(Study& study, int runs, double amplitude);  // runs 0..100000, amplitude [0, 10] rad/s

}  // namespace hopsim
