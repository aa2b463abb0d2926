// Cost of one HopSim step of the 2D monopod (collision, estimation, control,
// dWorldStep; telemetry off) against a bare loop of dSpaceCollide +
// dWorldStep over the same bodies with fixed (prerecorded) forces. Both loops
// rebuild the robot every 2 s of simulated time. Prints the ratio of median
// CPU times measured in this run; repetitions are interleaved by default.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "hopsim/model/model.hpp"
#include "hopsim/run/simulation.hpp"
#include "test_support.hpp"

namespace {

using namespace hopsim;

constexpr int kStepsPerEpisode = 400;  // 2 s at 0.005 s

const RobotSpec& spec() {
  static const RobotSpec s = test::shipped_robot("monopod2d.toml");
  return s;
}

void HopSimStep(benchmark::State& state) {
  MotionCommand command;
  command.velocity = {1.2, 0};
  auto sim = std::make_unique<Simulation>(spec(), command);
  int step = 0;
  for (auto _ : state) {
    if (++step == kStepsPerEpisode) {
      sim = std::make_unique<Simulation>(spec(), command);
      step = 0;
    }
    sim->step();
  }
  state.SetItemsProcessed(state.iterations());
}

void BareOdeStep(benchmark::State& state) {
  // The forces HopSim's controller chose, recorded beforehand: the bare loop
  // then follows the same trajectory with the same contacts, so the two
  // differ by exactly estimation, control and bookkeeping.
  MotionCommand command;
  command.velocity = {1.2, 0};
  std::vector<Command> recorded;
  {
    Simulation sim(spec(), command);
    for (int n = 0; n < kStepsPerEpisode; ++n) {
      sim.step();
      recorded.push_back(sim.command());
    }
  }
  auto model = std::make_unique<HopperModel>(spec(), InitialConditions{});
  int step = 0;
  for (auto _ : state) {
    if (++step == kStepsPerEpisode) {
      model = std::make_unique<HopperModel>(spec(), InitialConditions{});
      step = 0;
    }
    model->collide();  // dSpaceCollide and the contact joints
    model->apply(recorded[step]);
    model->step();     // dWorldStep, empty the contact group
  }
  state.SetItemsProcessed(state.iterations());
}

BENCHMARK(HopSimStep)->MinTime(1.0);
BENCHMARK(BareOdeStep)->MinTime(1.0);

class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    // CPU time: the machine is shared. With --benchmark_repetitions the median counts.
    for (const auto& run : runs) {
      const std::string name = run.run_name.function_name;
      if (run.run_type == Run::RT_Aggregate && run.aggregate_name != "median") continue;
      if (run.run_type == Run::RT_Aggregate || !ns_per_step_.count(name)) ns_per_step_[name] = run.GetAdjustedCPUTime();
    }
    ConsoleReporter::ReportRuns(runs);
  }
  void Finalize() override {
    ConsoleReporter::Finalize();
    double hopsim = ns_per_step_["HopSimStep"], bare = ns_per_step_["BareOdeStep"];
    if (hopsim > 0 && bare > 0)
      std::printf("HopSim step / bare ODE step = %.3f (%.0f ns vs %.0f ns CPU per step)\n", hopsim / bare, hopsim, bare);
  }

 private:
  std::map<std::string, double> ns_per_step_;
};

}  // namespace

int main(int argc, char** argv) {
  // Defaults that make the ratio trustworthy on a shared machine; flags given override them.
  std::vector<char*> args(argv, argv + argc);
  std::string repetitions = "--benchmark_repetitions=9", interleave = "--benchmark_enable_random_interleaving=true";
  if (argc == 1) {
    args.push_back(repetitions.data());
    args.push_back(interleave.data());
  }
  int count = static_cast<int>(args.size());
  benchmark::Initialize(&count, args.data());
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
