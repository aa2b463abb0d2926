// Frames per second at 640x480: rendering alone (on flat ground, and on a
// terrain: BM_RenderTerrain), PNG encoding alone (each
// deflate stage inside the same encoder: SUB filter, PNG framing), and
// rendering with PNG writing through FrameWriter; the last lines printed
// compare the deflate stages' file sizes with zlib level 6 and writing with
// rendering alone. Counters: fps (wall clock), cpu_ms (CPU time per frame:
// of all threads for rendering, of the encoding thread for encoding; less
// sensitive to other load on the machine), encode_ms (writer-thread CPU per
// frame), png_kB (file size, mean over the frames).
//
//   ./render_bench [--benchmark_min_time=2] [--benchmark_repetitions=5]
//   taskset -c 0 ./render_bench     # on one core

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <sys/resource.h>
#include <unistd.h>

#include <zlib.h>

#include "hopsim/io/thread_clock.hpp"
#include "hopsim/render/frame_writer.hpp"
#include "hopsim/render/png_encoder.hpp"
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

enum class BenchGround { Steps, Rough };

// Ground grids like the terrain module's (0.02 m along x): a planar robot's
// step, pit, stairs and slope along x, or a 3D robot's rough ground.
std::shared_ptr<const hopsim::HeightGrid> bench_ground(BenchGround kind) {
  auto grid = std::make_shared<hopsim::HeightGrid>();
  grid->x0 = -10;
  grid->dx = 0.02;
  grid->nx = 5501;  // to x = 100 m
  const bool rough = kind == BenchGround::Rough;
  grid->ny = rough ? 201 : 2;
  grid->y0 = rough ? -10 : -0.5;
  grid->dy = rough ? 0.1 : 1.0;
  grid->z.resize(static_cast<std::size_t>(grid->nx) * grid->ny);
  for (int j = 0; j < grid->ny; ++j) {
    for (int i = 0; i < grid->nx; ++i) {
      const double x = grid->x0 + i * grid->dx, y = grid->y0 + j * grid->dy;
      double z = 0;
      if (rough) {
        z = 0.05 * std::sin(9.0 * x + 2 * std::sin(1.3 * y)) * std::cos(7.0 * y + std::sin(0.7 * x));
      } else {
        if (i >= 550) z += 0.3;                // step up at x = 1
        if (i >= 600 && i < 630) z -= 2.0;     // a pit from x = 2 to 2.6
        for (int riser = 0; riser < 10; ++riser) {
          if (i >= 700 + 15 * riser) z += 0.1;  // stairs from x = 4, a riser every 0.3 m
        }
        if (x > 8) z += 0.1 * (x - 8);         // then a slope
      }
      grid->z[static_cast<std::size_t>(j) * grid->nx + i] = z;
    }
  }
  return grid;
}

// The hopping sequence over a terrain (the mesh is rebuilt as the camera
// crosses whole metres), against BM_Render's flat ground.
void BM_RenderTerrain(benchmark::State& state) {
  hopsim::Renderer renderer(bench_render_options());
  const hopsim::CameraRig rig = test_rig();
  const auto ground = bench_ground(static_cast<BenchGround>(state.range(0)));
  std::vector<std::uint8_t> rgb;
  int frame = 0;
  hopsim::Scene first = hopping_scene(0);
  first.ground = ground;
  renderer.render(first, hopsim::camera_for(rig, first), rgb);  // warm-up
  const double cpu_started = process_cpu_seconds();
  for (auto _ : state) {
    hopsim::Scene scene = hopping_scene(frame++);
    scene.ground = ground;
    renderer.render(scene, hopsim::camera_for(rig, scene), rgb);
    benchmark::DoNotOptimize(rgb.data());
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()),
                                             benchmark::Counter::kIsRate);
  state.counters["cpu_ms"] = 1000.0 * (process_cpu_seconds() - cpu_started) / state.iterations();
}
BENCHMARK(BM_RenderTerrain)
    ->ArgName("rough")
    ->Arg(static_cast<int>(BenchGround::Steps))
    ->Arg(static_cast<int>(BenchGround::Rough))
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// Frames of the hopping sequence, as the writers get them.
std::vector<std::vector<std::uint8_t>> bench_frames() {
  hopsim::Renderer renderer(bench_render_options());
  std::vector<std::vector<std::uint8_t>> frames;
  for (int frame = 0; frame < 60; frame += 6) {
    const hopsim::Scene scene = hopping_scene(frame);
    frames.push_back(renderer.render(scene, hopsim::camera_for(test_rig(), scene)));
  }
  return frames;
}

// The deflate stage inside the same encoder. HopSim's own run-length
// deflate, measured against these before it was dropped (commit "PNG files
// through io/atomic_file", Debian 12, 2 cores): 2.6 ms CPU per frame with
// files 40 % larger than zlib level 6's; libdeflate level 1 4.2 ms, 13 %.
enum class Deflate { Libdeflate, Zlib1, Zlib6 };

// zlib on the same SUB-filtered scanlines the encoder deflates: the size
// reference. The stream alone (PNG framing adds 57 bytes).
std::size_t zlib_stream_size(const std::vector<std::uint8_t>& rgb, int level,
                             std::vector<std::uint8_t>& filtered, std::vector<std::uint8_t>& out) {
  const std::size_t row_bytes = kWidth * 3;
  filtered.resize(kHeight * (row_bytes + 1));
  for (int row = 0; row < kHeight; ++row) {
    const std::uint8_t* in = rgb.data() + row * row_bytes;
    std::uint8_t* line = filtered.data() + row * (row_bytes + 1);
    line[0] = 1;
    for (std::size_t i = 0; i < row_bytes; ++i) line[i + 1] = i < 3 ? in[i] : in[i] - in[i - 3];
  }
  out.resize(compressBound(filtered.size()));
  uLongf size = out.size();
  compress2(out.data(), &size, filtered.data(), filtered.size(), level);
  return size;
}

void BM_EncodePng(benchmark::State& state) {
  const auto deflate = static_cast<Deflate>(state.range(0));
  const auto frames = bench_frames();
  hopsim::PngEncoder encoder;  // as each FrameWriter thread holds one
  std::vector<std::uint8_t> filtered, out;
  std::size_t bytes = 0;
  std::size_t index = 0;
  const double cpu_started = hopsim::thread_cpu_seconds();
  for (auto _ : state) {
    const std::vector<std::uint8_t>& rgb = frames[index++ % frames.size()];
    if (deflate == Deflate::Zlib1 || deflate == Deflate::Zlib6) {
      bytes += zlib_stream_size(rgb, deflate == Deflate::Zlib1 ? 1 : 6, filtered, out) + 57;
    } else {
      bytes += encoder.encode(kWidth, kHeight, rgb).size();
    }
  }
  state.counters["cpu_ms"] = 1000.0 * (hopsim::thread_cpu_seconds() - cpu_started) / state.iterations();
  state.counters["png_kB"] = static_cast<double>(bytes) / 1000.0 / state.iterations();
}
BENCHMARK(BM_EncodePng)
    ->ArgName("deflate")
    ->Arg(static_cast<int>(Deflate::Libdeflate))
    ->Arg(static_cast<int>(Deflate::Zlib1))
    ->Arg(static_cast<int>(Deflate::Zlib6))
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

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

// Keeps each benchmark's counters to compare them at the end: the median
// when run with --benchmark_repetitions, else the single run.
class CounterKeepingReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      if (run.aggregate_name == "median" || (run.aggregate_name.empty() && run.repetitions <= 1)) {
        for (const auto& [name, counter] : run.counters) counters_[run.run_name.str()][name] = counter.value;
      }
    }
    ConsoleReporter::ReportRuns(runs);
  }
  // Counter `counter` of benchmark `name`, 0 if it did not run.
  double get(const std::string& name, const std::string& counter) const {
    const auto run = counters_.find(name);
    if (run == counters_.end()) return 0;
    const auto value = run->second.find(counter);
    return value == run->second.end() ? 0 : value->second;
  }
  const std::map<std::string, std::map<std::string, double>>& counters() const { return counters_; }

 private:
  std::map<std::string, std::map<std::string, double>> counters_;  // by benchmark, then counter
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  CounterKeepingReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  const char* deflate_names[] = {"libdeflate level 1", "zlib level 1", "zlib level 6"};
  const double zlib6_kB = reporter.get("BM_EncodePng/deflate:2/real_time", "png_kB");
  for (int deflate = 0; deflate < 3; ++deflate) {
    const std::string name = "BM_EncodePng/deflate:" + std::to_string(deflate) + "/real_time";
    const double kB = reporter.get(name, "png_kB");
    if (kB == 0) continue;
    std::printf("%-20s %6.2f ms CPU per frame, %6.1f kB", deflate_names[deflate],
                reporter.get(name, "cpu_ms"), kB);
    if (zlib6_kB > 0) std::printf(", %+5.1f%% size vs zlib level 6", 100.0 * (kB / zlib6_kB - 1));
    std::printf("\n");
  }
  const double render_fps = reporter.get("BM_Render/real_time", "fps");
  if (render_fps == 0) return 0;
  for (const auto& [name, counters] : reporter.counters()) {
    if (name.rfind("BM_RenderTerrain", 0) != 0) continue;
    const double flat_cpu_ms = reporter.get("BM_Render/real_time", "cpu_ms");
    std::printf("%s: %.2f ms CPU per frame, %.2fx the flat ground's\n", name.c_str(),
                counters.at("cpu_ms"), counters.at("cpu_ms") / flat_cpu_ms);
  }
  for (const auto& [name, counters] : reporter.counters()) {
    if (name.rfind("BM_RenderAndWritePng", 0) != 0) continue;
    const double rate = counters.at("fps");
    std::printf("%s: %.1f frames/s, %.2fx the time of rendering alone (%+.0f%%)\n", name.c_str(),
                rate, render_fps / rate, 100.0 * (render_fps / rate - 1));
  }
  return 0;
}
