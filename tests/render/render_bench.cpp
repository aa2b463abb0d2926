// Frames per second at 640x480: rendering alone, PNG encoding alone, and
// rendering with PNG writing through FrameWriter; the last lines printed
// compare writing with rendering alone. Counters: fps (wall clock), cpu_ms
// (CPU time of all threads per frame; less sensitive to other load on the
// machine), encode_ms (writer-thread CPU per frame), png_kB (file size).
//
//   ./render_bench [--benchmark_min_time=2] [--benchmark_repetitions=5]

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <sys/resource.h>
#include <unistd.h>

#include "hopsim/render/frame_writer.hpp"
#include "hopsim/render/png_image.hpp"
#include "hopsim/render/renderer.hpp"

namespace {

// A test viewpoint: the reference code's monopod framing, written here
// because these tests draw synthetic scenes without robot files.
hopsim::CameraRig test_rig() { return {true, {0.6, -3.26, 0.8}, {101.0, -6.5, 0.0}}; }

constexpr int kWidth = 640;   // px
constexpr int kHeight = 480;  // px

// A monopod-like robot moving along x: body box, leg and slider capsules, foot sphere.
hopsim::Scene hopping_scene(int frame) {
  const double x = 0.01 * frame;  // m, 0.3 m/s at 30 frames per second
  const double z = 1.0 + 0.1 * std::sin(0.2 * frame);
  const double tilt = 0.15;  // rad, leg swung about y
  const hopsim::Quaternion leg_turn{std::cos(tilt / 2), 0, std::sin(tilt / 2), 0};
  hopsim::Scene scene;
  scene.time = frame / 30.0;
  scene.shapes.push_back({hopsim::ShapeKind::Box, {0.8, 0.1, 0.1}, {{x, 0, z}, {1, 0, 0, 0}},
                          {0.85f, 0.2f, 0.15f, 1}});
  scene.shapes.push_back({hopsim::ShapeKind::Capsule, {0.03, 0.45, 0},
                          {{x - 0.035, 0, z - 0.28}, leg_turn}, {0.3f, 0.35f, 0.8f, 1}});
  scene.shapes.push_back({hopsim::ShapeKind::Capsule, {0.018, 0.4, 0},
                          {{x - 0.085, 0, z - 0.65}, leg_turn}, {0.8f, 0.8f, 0.3f, 1}});
  scene.shapes.push_back({hopsim::ShapeKind::Sphere, {0.025, 0, 0},
                          {{x - 0.115, 0, z - 0.88}, {1, 0, 0, 0}}, {0.2f, 0.2f, 0.2f, 1}});
  scene.focus = {x, 0, z};
  return scene;
}

hopsim::RenderOptions bench_render_options() {
  hopsim::RenderOptions options;
  options.width = kWidth;
  options.height = kHeight;
  return options;
}

// s, CPU time of the whole process (all threads: llvmpipe's, the writers').
double process_cpu_seconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

std::string fresh_directory(const char* name) {
  const auto directory = std::filesystem::temp_directory_path() /
                         ("hopsim_render_bench_" + std::to_string(getpid()) + "_" + name);
  std::filesystem::remove_all(directory);
  std::filesystem::create_directories(directory);
  return directory.string();
}

void BM_Render(benchmark::State& state) {
  hopsim::Renderer renderer(bench_render_options());
  const hopsim::CameraRig rig = test_rig();
  std::vector<std::uint8_t> rgb;
  int frame = 0;
  renderer.render(hopping_scene(0), hopsim::camera_for(rig, hopping_scene(0)), rgb);  // warm-up
  const double cpu_started = process_cpu_seconds();
  for (auto _ : state) {
    const hopsim::Scene scene = hopping_scene(frame++);
    renderer.render(scene, hopsim::camera_for(rig, scene), rgb);
    benchmark::DoNotOptimize(rgb.data());
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()),
                                             benchmark::Counter::kIsRate);
  state.counters["cpu_ms"] = 1000.0 * (process_cpu_seconds() - cpu_started) / state.iterations();
}
BENCHMARK(BM_Render)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_EncodePng(benchmark::State& state) {
  hopsim::Renderer renderer(bench_render_options());
  const hopsim::Scene scene = hopping_scene(0);
  const std::vector<std::uint8_t> rgb = renderer.render(scene, hopsim::camera_for({}, scene));
  const std::string directory = fresh_directory("encode");
  const std::string path = directory + "/frame.png";
  hopsim::PngEncoder encoder;  // as each FrameWriter thread holds one
  for (auto _ : state) encoder.write(path, kWidth, kHeight, rgb);
  state.counters["png_kB"] = static_cast<double>(std::filesystem::file_size(path)) / 1000.0;
  std::filesystem::remove_all(directory);
}
BENCHMARK(BM_EncodePng)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_RenderAndWritePng(benchmark::State& state) {
  hopsim::Renderer renderer(bench_render_options());
  const hopsim::CameraRig rig = test_rig();
  const std::string directory = fresh_directory("frames");
  renderer.render(hopping_scene(0), hopsim::camera_for(rig, hopping_scene(0)));  // warm-up
  hopsim::FrameWriterOptions writer_options;
  writer_options.frames_dir = directory;
  writer_options.width = kWidth;
  writer_options.height = kHeight;
  writer_options.png_threads = static_cast<int>(state.range(0));
  hopsim::FrameWriter writer(writer_options);
  int frame = 0;
  const double cpu_started = process_cpu_seconds();
  for (auto _ : state) {  // as FrameRecorder::record does it
    const hopsim::Scene scene = hopping_scene(frame++);
    std::vector<std::uint8_t> rgb = writer.take_buffer();
    renderer.render(scene, hopsim::camera_for(rig, scene), rgb);
    writer.submit(std::move(rgb));
  }
  const hopsim::FrameWriterStats stats = writer.finish();  // inside the timing: all frames on disk
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()),
                                             benchmark::Counter::kIsRate);
  state.counters["encode_ms"] = 1000.0 * stats.encode_s / stats.frames;
  state.counters["cpu_ms"] = 1000.0 * (process_cpu_seconds() - cpu_started) / state.iterations();
  std::filesystem::remove_all(directory);
}
BENCHMARK(BM_RenderAndWritePng)
    ->ArgName("png_threads")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// Keeps each benchmark's frames per second to compare them at the end: the
// median when run with --benchmark_repetitions, else the single run.
class RateKeepingReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      const auto fps = run.counters.find("fps");
      if (fps == run.counters.end()) continue;
      if (run.aggregate_name == "median" || (run.aggregate_name.empty() && run.repetitions <= 1)) {
        fps_[run.run_name.str()] = fps->second.value;
      }
    }
    ConsoleReporter::ReportRuns(runs);
  }
  const std::map<std::string, double>& fps() const { return fps_; }

 private:
  std::map<std::string, double> fps_;  // frames per second by benchmark name
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  RateKeepingReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  const auto& fps = reporter.fps();
  const auto render_only = fps.find("BM_Render/real_time");
  if (render_only == fps.end()) return 0;
  for (const auto& [name, rate] : fps) {
    if (name == render_only->first) continue;
    std::printf("%s: %.1f frames/s, %.2fx the time of rendering alone (%+.0f%%)\n", name.c_str(),
                rate, render_only->second / rate, 100.0 * (render_only->second / rate - 1));
  }
  return 0;
}
