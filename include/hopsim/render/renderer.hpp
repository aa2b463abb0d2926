// Draws a Scene the way ODE's drawstuff does, in OpenGL passes: the sky dome
// (cached per camera orientation), the tiled ground fading into haze (with a
// terrain, Scene::ground, its mesh shaded by tilt and the flat plane beside
// it), the shapes' dark shadows flattened onto the ground, then the lit,
// smooth-shaded shapes. The geometry comes from camera, shape_mesh,
// sky_and_ground and terrain_mesh.
// Knows nothing of ODE or of robots; pixels come back as RGB8 rows.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hopsim/render/camera.hpp"
#include "hopsim/render/offscreen_context.hpp"
#include "hopsim/render/scene.hpp"

namespace hopsim {

struct RenderOptions {
  int width = 640;           // px
  int height = 480;          // px
  bool textures = true;      // false: flat ground colour and plain sky (drawstuff -notex)
  bool shadows = true;       // false: no shadows (drawstuff -noshadows)
  std::string textures_dir;  // holds ground.png and sky.png; empty: the source tree's textures/
};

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
