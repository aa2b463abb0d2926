// The world around the robot, as drawstuff draws it: a cloud dome centred on
// the eye and a tiled ground whose texture is fixed to the world, fading into
// the horizon's haze. Vertex arrays only (pure, no GL); the GL passes draw them.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "hopsim/core/geometry.hpp"
#include "hopsim/render/png_image.hpp"
#include "hopsim/render/scene.hpp"

namespace hopsim {

inline constexpr double kGroundTile = 1.0;        // m, one repeat of ground.png
inline constexpr double kGroundHalfSize = 150.0;  // m, ground reaches past the far plane
inline constexpr int kGroundCells = 24;           // per side; keeps per-vertex fog and clipping accurate
inline constexpr double kSkyRadius = 50.0;        // m, dome around the eye, inside the far plane
inline constexpr double kSkyRepeats = 2.0;        // sky.png repeats around the horizon
inline constexpr int kSkySlices = 64;             // segments of the dome around the horizon
inline constexpr float kFogStart = 30.0f;         // m, distance where the ground starts to fade into haze
inline constexpr float kFogEnd = 95.0f;           // m, fully haze just before the ground is clipped
inline constexpr std::array<float, 4> kFlatGroundColor{0.5f, 0.5f, 0.3f, 1.0f};  // drawstuff's -notex ground
inline constexpr std::array<float, 4> kPlainSkyColor{0.25f, 0.55f, 0.95f, 1.0f};  // sky without textures

// An unlit textured surface: indexed triangles, floats as GL draws them.
struct TexturedMesh {
  std::vector<float> positions;        // xyz per vertex, m
  std::vector<float> texcoords;        // st per vertex
  std::vector<std::uint32_t> indices;  // three per triangle

  void clear();
  std::uint32_t vertex_count() const { return static_cast<std::uint32_t>(positions.size() / 3); }
};

// The dome, relative to the eye, rings from just below the horizon to the
// zenith; sky.png's row 0 is the zenith and it repeats kSkyRepeats times around.
void build_sky_dome(TexturedMesh& sky);

// Where the ground is centred for this camera: under the eye, rounded to
// whole tiles, so texture coordinates stay small and stay fixed to the world.
Vec3 ground_origin(const Camera& camera);

// A square of kGroundCells x kGroundCells cells on z = 0 around `origin`.
void build_ground(const Vec3& origin, TexturedMesh& ground);

// The ground texture's coordinates at a point on the ground, for the ground
// centred at `origin`: shadows drawn as darkened ground use the same mapping.
std::array<float, 2> ground_texcoord(const Vec3& on_ground, const Vec3& origin);

// The sky texture's mean colour along its bottom row (the horizon), opaque:
// the haze the ground fades into and the colour behind everything.
std::array<float, 4> horizon_color(const RgbImage& sky);

}  // namespace hopsim
