// A parameter study (thesis chapter 3; SPEC section 6): a base robot and
// either a list of named cases or a grid, each case a set of robot-file
// overrides validated exactly like --set, and the command its runs follow
// (command.speed, command.heading_deg: study keys, not robot-file keys).
// Loaded and validated whole before anything runs, so a bad study file
// writes nothing.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hopsim/spec/robot_spec.hpp"
#include "hopsim/terrain/terrain.hpp"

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

// The command every run of a case follows: forward (along the heading in
// 3D) at a constant speed.
struct CaseCommand {
  double speed_mps = 0;    // m/s; unset in the study: min(controller.max_speed, the limit in force), as the executables
  double heading_deg = 0;  // deg from the world's x axis (3D only); unset: 0
  // A push (push-recovery studies): this impulse over kStudyPushDuration, in
  // this horizontal direction (world frame, deg from x; 2D: 0 or 180), at
  // half the run plus a seeded phase (study_push_time). 0 N s: none.
  double push_impulse_ns = 0;
  double push_direction_deg = 0;
  double terrain_scale = 1;  // the study's terrain's heights and angles times this
};

// A study's push: 0.1 s, at duration/2 plus a phase in [0, 0.6) s (about two
// hops of every robot) from the run's seed, so the ensemble meets every
// part of the hop; the second half's statistics then cover the recovery.
inline constexpr double kStudyPushDuration = 0.1;  // s
inline constexpr double kStudyPushPhaseWindow = 0.6;  // s
double study_push_time(double duration_s, int seed);

struct StudyCase {
  std::string id;                             // unique, printable, no commas or quotes
  std::vector<Override> overrides;            // base overrides merged with the case's own (case wins), command keys too
  std::vector<std::string> parameter_values;  // TOML text the case runs with, one per Study::parameter_keys
  CaseCommand command;
};

// The study keys that set the command, beside the robot-file keys of a case, an axis or [base].
inline constexpr const char* kCommandSpeedKey = "command.speed";
inline constexpr const char* kCommandHeadingKey = "command.heading_deg";
inline constexpr const char* kCommandPushImpulseKey = "command.push_impulse_ns";
inline constexpr const char* kCommandPushDirectionKey = "command.push_direction_deg";
inline constexpr const char* kCommandTerrainScaleKey = "command.terrain_scale";
bool is_command_key(const std::string& key);

struct GridAxis {
  std::string key;                  // robot-file key or command key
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
  std::optional<TerrainSpec> terrain;       // study.terrain: the ground every case runs on
  std::vector<std::string> parameter_keys;  // keys any case sets, robot-schema order, command keys last: the parameter columns
  std::vector<GridAxis> axes;               // non-empty for a grid (schema order; the first axis varies slowest)
  std::vector<StudyCase> cases;
  // Grid cases left out because their command.speed is beyond the case's
  // limit in force (controller.max_speed, or track_max_speed when tracking):
  // "ID: why", one per case. A speed no case can run is an error instead.
  std::vector<std::string> skipped_cases;
  bool sets_command = false;  // some case or [base] sets a command key: the CSV gets achieved_speed_mps
  int perturb_runs = 0;             // 0: one unperturbed run per case; N: seeds 1..N
  double perturb_amplitude = 0.01;  // rad/s
  StabilityLimits limits;
  std::vector<RobotSpec> specs;  // validated spec of each case, same order as cases
  // Each case's ground (its terrain_scale applied), built once and shared by
  // its runs; null without study.terrain. Same order as cases.
  std::vector<std::shared_ptr<const Terrain>> terrains;

  bool is_grid() const { return !axes.empty(); }
  bool varies_speed() const;  // command.speed is a parameter column: a speed study, with its plot
  bool varies_push() const;   // command.push_impulse_ns is one: a push-recovery study, with its polar plot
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
