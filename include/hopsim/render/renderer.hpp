// Draws a Scene the way ODE's drawstuff does: a sky dome with clouds, a
// tiled ground whose texture is fixed to the world, one directional light,
// smooth-shaded shapes and their dark shadows flattened onto the ground.
// Knows nothing of ODE or of robots; pixels come back as RGB8 rows.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hopsim/render/offscreen_context.hpp"
#include "hopsim/render/scene.hpp"

namespace hopsim {

// Where the camera is, as a robot file states it (render.camera_offset and
// render.camera_hpr): the renderer holds no robot's framing of its own.
struct CameraRig {
  bool follow = true;  // true: xyz is an offset from Scene::focus; false: absolute
  Vec3 xyz = Vec3::Zero();  // m, offset from the focus (follow) or world position (fixed)
  Vec3 hpr = Vec3::Zero();  // deg, drawstuff heading/pitch/roll (absolute in both modes)
};

// The camera for one frame: a following rig sits at focus + offset.
Camera camera_for(const CameraRig& rig, const Scene& scene);

struct RenderOptions {
  int width = 640;           // px
  int height = 480;          // px
  bool textures = true;      // false: flat ground colour and plain sky (drawstuff -notex)
  bool shadows = true;       // false: no shadows (drawstuff -noshadows)
  std::string textures_dir;  // holds ground.png and sky.png; empty: the source tree's textures/
};

// Pixel coordinates of a projected point: x to the right, y down, origin at
// the top-left corner of the image; pixel (i, j) covers [i, i+1) x [j, j+1).
struct PixelPoint {
  double x = 0;      // px
  double y = 0;      // px
  double depth = 0;  // m, distance in front of the camera along its view axis
};

// Projects a world point with the same camera model the renderer draws
// with. Empty if the point is behind the camera or outside the near/far range.
std::optional<PixelPoint> project_to_pixel(const Camera& camera, int width, int height,
                                           const Vec3& world_point);

// Where a world point's shadow falls on the ground (z = 0), along the light.
Vec3 shadow_on_ground(const Vec3& world_point);

// The texture directory used when RenderOptions::textures_dir is empty.
std::string default_textures_dir();

class Renderer {
 public:
  // Creates the off-screen context and loads the textures (when enabled).
  // Throws InputError for a bad size, EnvironmentError naming a missing or
  // unreadable texture file.
  explicit Renderer(const RenderOptions& options);
  ~Renderer();

  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Draws `scene` from `camera` and reads the pixels back into `rgb`
  // (resized to width x height x 3, rows top to bottom). Makes this
  // renderer's context current on the calling thread first.
  void render(const Scene& scene, const Camera& camera, std::vector<std::uint8_t>& rgb);
  std::vector<std::uint8_t> render(const Scene& scene, const Camera& camera);

  std::optional<PixelPoint> project(const Camera& camera, const Vec3& world_point) const {
    return project_to_pixel(camera, width(), height(), world_point);
  }

  int width() const { return options_.width; }    // px
  int height() const { return options_.height; }  // px
  const RenderOptions& options() const { return options_; }

 private:
  struct GlResources;  // textures and meshes, valid only with the context

  void draw_sky(const Camera& camera);   // the dome, for the camera's orientation only
  void cache_sky(const Camera& camera);  // draws the sky alone and keeps its pixels

  RenderOptions options_;
  OffscreenContext context_;
  std::unique_ptr<GlResources> gl_;
};

}  // namespace hopsim
