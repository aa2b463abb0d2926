// Cost of one HopSim step of the 2D monopod (collision, estimation, control,
// dWorldStep; telemetry off) against a bare loop of dSpaceCollide +
// dWorldStep over the same bodies with fixed forces. Both loops rebuild the
// robot every 2 s of simulated time so they see the same kind of contacts.
// Prints the ratio measured in this run.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <memory>

#include "hopsim/model.hpp"
#include "hopsim/simulation.hpp"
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
  Command fixed;
  fixed.legs[0].slider_force = spec().controller.ks * spec().slider.upper_stop;  // the flight thrust
  fixed.legs[0].slider_lower_stop = spec().slider.lower_stop;
  auto model = std::make_unique<HopperModel>(spec(), InitialConditions{});
  int step = 0;
  for (auto _ : state) {
    if (++step == kStepsPerEpisode) {
      model = std::make_unique<HopperModel>(spec(), InitialConditions{});
      step = 0;
    }
    model->collide();  // dSpaceCollide and the contact joints
    model->apply(fixed);
    model->step();     // dWorldStep, empty the contact group
  }
  state.SetItemsProcessed(state.iterations());
}

BENCHMARK(HopSimStep)->MinTime(1.0);
BENCHMARK(BareOdeStep)->MinTime(1.0);

class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const auto& run : runs) ns_per_step_[run.benchmark_name()] = run.GetAdjustedCPUTime();  // CPU time: the machine is shared
    ConsoleReporter::ReportRuns(runs);
  }
  void Finalize() override {
    ConsoleReporter::Finalize();
    double hopsim = ns_per_step_["HopSimStep/min_time:1.000"], bare = ns_per_step_["BareOdeStep/min_time:1.000"];
    if (hopsim > 0 && bare > 0)
      std::printf("HopSim step / bare ODE step = %.3f (%.0f ns vs %.0f ns CPU per step)\n", hopsim / bare, hopsim, bare);
  }

 private:
  std::map<std::string, double> ns_per_step_;
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
