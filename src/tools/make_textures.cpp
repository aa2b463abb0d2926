// Writes the renderer's textures, ground.png and sky.png, into a directory.
// Everything is procedural and seeded, so the output is byte-identical on
// every run; the results are kept in the repository's textures/ directory.
//
//   make_textures [DIR]   (default: textures)

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <numbers>
#include <string>

#include "hopsim/core/errors.hpp"
#include "hopsim/render/png_image.hpp"

namespace {

constexpr std::uint32_t kSeed = 0x486f7053;  // "HopS"

// A well-mixed 32-bit hash of lattice coordinates: the noise's only source
// of randomness, identical on every platform.
std::uint32_t lattice_hash(std::int32_t x, std::int32_t y, std::uint32_t salt) {
  std::uint32_t h = kSeed ^ salt;
  h ^= static_cast<std::uint32_t>(x) * 0x9E3779B1u;
  h = (h ^ (h >> 16)) * 0x85EBCA6Bu;
  h ^= static_cast<std::uint32_t>(y) * 0xC2B2AE35u;
  h = (h ^ (h >> 13)) * 0x27D4EB2Fu;
  return h ^ (h >> 16);
}

double lattice_value(std::int32_t x, std::int32_t y, std::uint32_t salt) {
  return lattice_hash(x, y, salt) / 4294967295.0;  // 0..1
}

double smooth(double t) { return t * t * (3 - 2 * t); }

// Value noise in 0..1; with period > 0 it repeats every `period` lattice
// cells in both directions, so textures tile without seams.
double value_noise(double x, double y, int period, std::uint32_t salt) {
  const double fx = std::floor(x), fy = std::floor(y);
  auto wrap = [period](double cell) {
    auto i = static_cast<std::int32_t>(cell);
    if (period > 0) i = ((i % period) + period) % period;
    return i;
  };
  const std::int32_t x0 = wrap(fx), x1 = wrap(fx + 1), y0 = wrap(fy), y1 = wrap(fy + 1);
  const double tx = smooth(x - fx), ty = smooth(y - fy);
  const double bottom = std::lerp(lattice_value(x0, y0, salt), lattice_value(x1, y0, salt), tx);
  const double top = std::lerp(lattice_value(x0, y1, salt), lattice_value(x1, y1, salt), tx);
  return std::lerp(bottom, top, ty);
}

// Fractal sum of octaves, 0..1.
double fractal_noise(double x, double y, int period, int octaves, std::uint32_t salt) {
  double sum = 0, weight = 1, total = 0;
  for (int octave = 0; octave < octaves; ++octave) {
    sum += weight * value_noise(x, y, period, salt + octave);
    total += weight;
    x *= 2;
    y *= 2;
    period *= 2;
    weight *= 0.5;
  }
  return sum / total;
}

std::uint8_t to_byte(double value) {
  return static_cast<std::uint8_t>(std::clamp(std::lround(value), 0L, 255L));
}

struct Color {
  double r, g, b;  // 0..255
};

Color mix(const Color& a, const Color& b, double t) {
  return {std::lerp(a.r, b.r, t), std::lerp(a.g, b.g, t), std::lerp(a.b, b.b, t)};
}

void put(hopsim::RgbImage& image, int x, int y, const Color& color) {
  const std::size_t at = (static_cast<std::size_t>(y) * image.width + x) * 3;
  image.pixels[at] = to_byte(color.r);
  image.pixels[at + 1] = to_byte(color.g);
  image.pixels[at + 2] = to_byte(color.b);
}

// One metre of floor (the renderer repeats it every metre): 2 x 2 light and
// darker brown boards with a soft wood grain and thin seams, so motion over
// the floor is easy to see.
hopsim::RgbImage make_ground() {
  constexpr int kSize = 256;  // px per metre
  constexpr int kHalf = kSize / 2;
  const Color light{200, 172, 128};
  const Color dark{164, 134, 94};
  const Color seam{120, 96, 66};
  hopsim::RgbImage image{kSize, kSize, std::vector<std::uint8_t>(kSize * kSize * 3)};
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      const bool odd_square = (x / kHalf + y / kHalf) % 2 == 1;
      // Grain runs along x on light boards and along y on dark ones, like parquet.
      const double along = odd_square ? y : x;
      const double across = odd_square ? x : y;
      const double grain = fractal_noise(along / 64.0, across / 6.0, 0, 3, 11);
      const double stripe = 0.5 + 0.5 * std::sin(across / 5.0 + 6.0 * grain);
      const double blotch = fractal_noise(x / 32.0, y / 32.0, kSize / 32, 2, 23);
      Color color = odd_square ? dark : light;
      const double shade = 1.0 + 0.05 * (stripe - 0.5) + 0.06 * (blotch - 0.5);
      color = {color.r * shade, color.g * shade, color.b * shade};
      const int seam_x = std::min(x % kHalf, kHalf - 1 - x % kHalf);
      const int seam_y = std::min(y % kHalf, kHalf - 1 - y % kHalf);
      if (std::min(seam_x, seam_y) == 0) color = mix(color, seam, 0.6);
      put(image, x, y, color);
    }
  }
  return image;
}

// A panorama of the sky for a dome: x is azimuth (the image tiles across),
// row 0 is the zenith and the last row the horizon, with rows spaced so
// that t = 1 - sin(elevation), as the renderer maps it. Clouds are a noise
// layer seen in perspective: thin and flat towards the horizon, which is
// pale haze.
hopsim::RgbImage make_sky() {
  constexpr int kWidth = 512;   // px around half the horizon (the renderer repeats it twice)
  constexpr int kHeight = 128;  // px from zenith to horizon
  const Color zenith{58, 110, 200};
  const Color horizon{196, 214, 236};
  const Color cloud_top{250, 250, 252};
  const Color cloud_base{200, 206, 218};
  constexpr double kCloudHeight = 1.0;  // cloud layer height, arbitrary units
  constexpr double kCloudScale = 0.55;  // noise cells per unit of layer distance
  hopsim::RgbImage image{kWidth, kHeight, std::vector<std::uint8_t>(kWidth * kHeight * 3)};
  for (int y = 0; y < kHeight; ++y) {
    const double t = (y + 0.5) / kHeight;
    const double elevation = std::asin(std::clamp(1 - t, 0.0, 1.0));
    const double height_fraction = elevation / (std::numbers::pi / 2);
    const Color sky = mix(horizon, zenith, std::pow(height_fraction, 0.45));
    // Distance along the ground to where the view ray meets the cloud layer.
    const double reach = kCloudHeight / std::max(std::tan(elevation), 0.02);
    const double horizon_fade = std::clamp((elevation - 0.03) / 0.25, 0.0, 1.0);
    for (int x = 0; x < kWidth; ++x) {
      // Two repeats around the horizon: this image spans 180 deg of azimuth.
      const double azimuth = 2 * std::numbers::pi * x / kWidth;
      const double u = reach * std::cos(azimuth) * kCloudScale + 17.0;
      const double v = reach * std::sin(azimuth) * kCloudScale + 31.0;
      const double density = fractal_noise(u, v, 0, 5, 47);
      const double cover = std::clamp((density - 0.50) / 0.22, 0.0, 1.0);
      const double opacity = smooth(cover) * 0.9 * horizon_fade;
      const Color cloud = mix(cloud_base, cloud_top, std::clamp((density - 0.5) * 4, 0.0, 1.0));
      put(image, x, y, mix(sky, cloud, opacity));
    }
  }
  // The last row is exactly the haze colour the renderer fades the ground into.
  for (int x = 0; x < kWidth; ++x) put(image, x, kHeight - 1, horizon);
  return image;
}

int do_main(int argc, char** argv) {
  if (argc > 2) {
    std::fprintf(stderr, "usage: make_textures [DIR]\n");
    return hopsim::kExitInput;
  }
  const std::string directory = argc == 2 ? argv[1] : "textures";
  try {
    std::filesystem::create_directories(directory);
    hopsim::write_png(directory + "/ground.png", make_ground(), hopsim::PngCompression::Small);
    hopsim::write_png(directory + "/sky.png", make_sky(), hopsim::PngCompression::Small);
  } catch (const hopsim::EnvironmentError& error) {
    std::fprintf(stderr, "make_textures: %s\n", error.what());
    return hopsim::kExitEnvironment;
  } catch (const std::filesystem::filesystem_error& error) {
    std::fprintf(stderr, "make_textures: %s\n", error.what());
    return hopsim::kExitEnvironment;
  }
  std::printf("wrote %s/ground.png and %s/sky.png\n", directory.c_str(), directory.c_str());
  return hopsim::kExitOk;
}

}  // namespace

int main(int argc, char** argv) { return do_main(argc, argv); }
