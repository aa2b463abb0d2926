// Perturbed ensembles for the regression tests: hopping is chaotic beyond
// ~5 s (SPEC section 2), so behaviour is judged over seeded runs by window
// statistics and fall counts, never one trajectory.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <numeric>
#include <string>
#include <vector>

#include "hopsim/run/run.hpp"
#include "hopsim/run/telemetry.hpp"

namespace hopsim::test {

struct Ensemble {
  int falls = 0;
  std::vector<Summary> summaries;  // seed 1 first

  std::vector<double> values(const std::string& key) const {
    std::vector<double> out;
    for (const auto& s : summaries) out.push_back(s.number(key));
    return out;
  }
  double min(const std::string& key) const { auto v = values(key); return *std::min_element(v.begin(), v.end()); }
  double max(const std::string& key) const { auto v = values(key); return *std::max_element(v.begin(), v.end()); }
  double max_abs(const std::string& key) const { return std::max(std::abs(min(key)), std::abs(max(key))); }
  double mean(const std::string& key) const {
    auto v = values(key);
    return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
  }
};

// The executables' default command: forward at the file's v_max.
inline MotionCommand forward_at_max_speed(const RobotSpec& spec) {
  MotionCommand c;
  c.velocity = {spec.controller.max_speed, 0};
  return c;
}

// Runs seeds 1..runs of `base` (its start replaced by the seed's spin of
// `amplitude` rad/s). observer_for(seed) may hand each run an observer.
inline Ensemble run_ensemble(const RobotSpec& spec, RunRequest base, int runs, double amplitude = 0.01,
                             const std::function<StepObserver*(int seed)>& observer_for = {}) {
  Ensemble e;
  for (int seed = 1; seed <= runs; ++seed) {
    base.initial = perturbed_start(spec.dim, seed, amplitude);
    Summary s = run_simulation(spec, base, observer_for ? observer_for(seed) : nullptr).summary;
    if (s.number("fell") > 0) ++e.falls;
    e.summaries.push_back(std::move(s));
  }
  return e;
}

// A request for the default command over a duration (and gait).
inline RunRequest forward_run(const RobotSpec& spec, double duration_s, const std::string& gait = "") {
  RunRequest request;
  request.command = forward_at_max_speed(spec);
  request.duration_s = duration_s;
  request.gait = gait;
  return request;
}

// The telemetry CSV one run writes, as bytes (determinism tests).
inline std::string telemetry_bytes(const RobotSpec& spec, const RunRequest& request) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::tmpfile(), &std::fclose);
  EXPECT_NE(file, nullptr);
  if (!file) return {};
  {
    TelemetryWriter writer(file.get(), spec.leg_count());
    run_simulation(spec, request, &writer);
  }
  std::fflush(file.get());
  std::rewind(file.get());
  std::string bytes;
  char buffer[1 << 16];
  for (size_t n; (n = std::fread(buffer, 1, sizeof buffer, file.get())) > 0;) bytes.append(buffer, n);
  return bytes;
}

// Two legs (or virtual legs) take turns: in every run their stance counts
// differ by at most one, and each stood at least min_stances times.
inline void expect_alternating(const Ensemble& e, const std::string& first_key, const std::string& second_key,
                               double min_stances) {
  for (size_t i = 0; i < e.summaries.size(); ++i) {
    const double first = e.summaries[i].number(first_key);
    const double second = e.summaries[i].number(second_key);
    EXPECT_LE(std::abs(first - second), 1) << "seed " << i + 1;
    EXPECT_GE(std::min(first, second), min_stances) << "seed " << i + 1;
  }
}

}  // namespace hopsim::test

// Every run of the ensemble has the metric inside [low, high].
#define EXPECT_ALL_IN(ensemble, key, low, high)  \
  do {                                           \
    EXPECT_GE((ensemble).min(key), low) << key;  \
    EXPECT_LE((ensemble).max(key), high) << key; \
  } while (0)
