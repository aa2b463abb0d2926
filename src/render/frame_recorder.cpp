#include "hopsim/render/frame_recorder.hpp"

#include <cerrno>
#include <charconv>
#include <chrono>
#include <climits>
#include <cstdio>
#include <cmath>
#include <filesystem>
#include <system_error>

#include "hopsim/core/errors.hpp"
#include "hopsim/render/offscreen_context.hpp"
#include "hopsim/render/textures.hpp"

namespace hopsim {

namespace {

constexpr double kMaxFps = 1000;  // frames per simulated second

// Whole positive decimal, no sign, no spaces; false otherwise.
bool parse_side(std::string_view text, int& value) {
  if (text.empty() || text.size() > 9) return false;
  const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
  return result.ec == std::errc() && result.ptr == text.data() + text.size() && text[0] != '+';
}

std::string quoted_number(double value) {
  return std::isfinite(value) ? std::to_string(value) : std::string(std::isnan(value) ? "nan" : "inf");
}

}  // namespace

std::pair<int, int> FrameRecorder::parse_size(std::string_view text, std::string_view option) {
  const std::size_t x = text.find('x');
  int width = 0;
  int height = 0;
  if (x == std::string_view::npos || !parse_side(text.substr(0, x), width) ||
      !parse_side(text.substr(x + 1), height)) {
    const FramebufferLimits limits = OffscreenContext::limits();
    throw InputError(std::string(option) + " " + std::string(text) +
                     ": expected WIDTHxHEIGHT in pixels, e.g. 640x480 (each " +
                     std::to_string(limits.min_width) + " .. " + std::to_string(limits.max_width) +
                     ")");
  }
  OffscreenContext::check_size(width, height, option);
  return {width, height};
}

int FrameRecorder::frame_count(double duration, double fps) {
  const double frames = std::floor(duration * fps + 1e-9);
  if (!(frames < static_cast<double>(INT_MAX))) return INT_MAX;  // also infinite runs
  return frames > 0 ? static_cast<int>(frames) : 0;
}

void FrameRecorder::validate(const FrameRecorderOptions& options) {
  if (!options.records()) return;
  if (!std::isfinite(options.fps) || options.fps <= 0 || options.fps > kMaxFps) {
    throw InputError("--fps " + quoted_number(options.fps) +
                     ": frames per simulated second must be > 0 and <= 1000");
  }
  OffscreenContext::check_size(options.width, options.height, "--size");
  if (std::isnan(options.duration) || options.duration < 0) {
    throw InputError("duration " + quoted_number(options.duration) + ": must be >= 0 s");
  }
  if (!options.video_path.empty()) {
    const std::string& video = options.video_path;
    if (video.size() <= 4 || video.compare(video.size() - 4, 4, ".mp4") != 0) {
      throw InputError("--video " + video + ": the file name must end in .mp4");
    }
    // H.264 in yuv420p halves the chroma resolution: both sides must be even.
    if (options.width % 2 != 0 || options.height % 2 != 0) {
      throw InputError("--video " + video + ": --size " + std::to_string(options.width) + "x" +
                       std::to_string(options.height) +
                       " must have an even width and height for H.264");
    }
    const std::filesystem::path parent = std::filesystem::path(video).parent_path();
    std::error_code error;
    if (!parent.empty() && !std::filesystem::is_directory(parent, error)) {
      throw EnvironmentError("--video " + video + ": directory " + parent.string() +
                             " does not exist");
    }
    FrameWriter::check_ffmpeg_available();
  }
  if (options.textures) {
    const std::string directory =
        options.textures_dir.empty() ? default_textures_dir() : options.textures_dir;
    for (const char* name : {"ground.png", "sky.png"}) {
      const std::string path = directory + "/" + name;
      std::error_code error;
      if (!std::filesystem::is_regular_file(path, error)) {
        throw EnvironmentError(path + ": texture not found (the renderer needs ground.png and "
                               "sky.png; --no-textures draws without them)");
      }
    }
  }
  // Last: the only check that changes the file system.
  if (!options.frames_dir.empty()) {
    const std::string& directory = options.frames_dir;
    std::error_code error;
    if (std::filesystem::exists(directory, error)) {
      if (!std::filesystem::is_directory(directory, error)) {
        throw InputError("--frames " + directory + ": exists and is not a directory");
      }
      if (!options.overwrite && !std::filesystem::is_empty(directory, error)) {
        throw InputError("--frames " + directory + ": directory is not empty (use --overwrite)");
      }
      if (error) {
        throw EnvironmentError("--frames " + directory + ": cannot list: " + error.message());
      }
    } else if (!std::filesystem::create_directories(directory, error) || error) {
      throw EnvironmentError("--frames " + directory +
                             ": cannot create the directory: " + error.message());
    }
    // A read-only file system would otherwise only show at the first frame.
    const std::string probe = directory + "/.hopsim_write_probe";
    std::FILE* file = std::fopen(probe.c_str(), "wb");
    if (file == nullptr) {
      throw EnvironmentError("--frames " + directory + ": cannot write into the directory: " +
                             std::generic_category().message(errno));
    }
    std::fclose(file);
    std::remove(probe.c_str());
  }
}

namespace {

RenderOptions render_options(const FrameRecorderOptions& options) {
  RenderOptions render;
  render.width = options.width;
  render.height = options.height;
  render.textures = options.textures;
  render.shadows = options.shadows;
  render.textures_dir = options.textures_dir;
  return render;
}

FrameWriterOptions writer_options(const FrameRecorderOptions& options) {
  FrameWriterOptions writer;
  writer.frames_dir = options.frames_dir;
  writer.video_path = options.video_path;
  writer.width = options.width;
  writer.height = options.height;
  writer.fps = options.fps;
  return writer;
}

}  // namespace

FrameRecorder::FrameRecorder(const FrameRecorderOptions& options)
    : options_(options),
      frame_limit_(frame_count(options.duration, options.fps)),
      renderer_(render_options(options)),
      writer_(writer_options(options)) {}

bool FrameRecorder::due(double t, double step) const {
  if (next_frame_ >= frame_limit_) return false;
  // Half a step of slack picks the state nearest to the frame time and
  // absorbs rounding in t accumulated by the caller.
  return t >= next_frame_ / options_.fps - step / 2;
}

void FrameRecorder::record(const Scene& scene) {
  std::vector<std::uint8_t> rgb = writer_.take_buffer();
  const auto started = std::chrono::steady_clock::now();
  renderer_.render(scene, camera_for(options_.camera, scene), rgb);
  render_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  writer_.submit(std::move(rgb));
  ++next_frame_;
}

FrameStats FrameRecorder::finish() {
  const FrameWriterStats written = writer_.finish();
  FrameStats stats;
  stats.frames = written.frames;
  stats.render_s = render_s_;
  stats.encode_s = written.encode_s;
  return stats;
}

}  // namespace hopsim
