// The biped renders: `biped --frames` writes one PNG per frame, showing the
// robot where its following camera (robots/biped.toml [render]) puts it.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "hopsim/render/png_image.hpp"
#include "hopsim/render/renderer.hpp"
#include "hopsim/run/robot_scene.hpp"
#include "test_support.hpp"

namespace hopsim {
namespace {

namespace fs = std::filesystem;

struct Pixel {
  int r, g, b;
};

Pixel pixel_at(const RgbImage& image, double x, double y) {
  const std::size_t i = (static_cast<std::size_t>(y) * image.width + static_cast<std::size_t>(x)) * 3;
  return {image.pixels[i], image.pixels[i + 1], image.pixels[i + 2]};
}

// The body box's orange-red, lit or shaded: red well above green and blue
// (the ground's light brown has r/g about 1.3, the sky is blue).
bool body_coloured(Pixel p) { return p.r > 60 && p.r > 1.8 * p.g && p.r > 2.5 * p.b; }

class TemporaryDirectory {
 public:
  TemporaryDirectory() {
    std::string pattern = (fs::temp_directory_path() / "biped_frames_XXXXXX").string();
    if (mkdtemp(pattern.data())) path_ = pattern;
  }
  ~TemporaryDirectory() {
    std::error_code ignored;
    if (!path_.empty()) fs::remove_all(path_, ignored);
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

TEST(BipedFrames, OnePngPerFrameShowingTheBodyWhereTheCameraLooks) {
  TemporaryDirectory directory;
  ASSERT_FALSE(directory.path().empty());
  const fs::path frames = directory.path() / "frames";
  // 1 s at 10 fps: frames at t = 0, 0.1, ..., 0.9 (several hops at 0.34 s each).
  const std::string command = test::program("biped") + " --quiet --duration 1 --fps 10 --frames " + frames.string();
  ASSERT_EQ(std::system(command.c_str()), 0) << command;

  int files = 0;
  for (const auto& entry : fs::directory_iterator(frames)) files += entry.path().extension() == ".png";
  EXPECT_EQ(files, 10);

  // The following camera keeps the body centre at a fixed pixel; sample the
  // box a quarter of its length either side of the centre (the legs hang
  // from the centre itself).
  const RobotSpec spec = test::shipped_robot("biped.toml");
  CameraRig rig;
  rig.xyz = spec.render.camera_offset;
  rig.hpr = spec.render.camera_hpr;
  Scene scene;
  scene.focus = spec.body.position;
  const Camera camera = camera_for(rig, scene);
  RgbImage first;
  for (int frame : {1, 4, 10}) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%06d.png", frame);
    const RgbImage image = read_png((frames / name).string());
    ASSERT_EQ(image.width, 640);
    ASSERT_EQ(image.height, 480);
    for (double dx : {-0.2, 0.2}) {
      const Vec3 point = {scene.focus[0] + dx, scene.focus[1], scene.focus[2]};
      const auto pixel = project_to_pixel(camera, image.width, image.height, point);
      ASSERT_TRUE(pixel.has_value());
      const Pixel p = pixel_at(image, pixel->x, pixel->y);
      EXPECT_TRUE(body_coloured(p)) << name << " at x offset " << dx << ": rgb " << p.r << "," << p.g << "," << p.b;
    }
    if (frame == 1)
      first = image;
    else
      EXPECT_NE(image.pixels, first.pixels) << name << " is the same picture as frame 1: nothing moved";
  }
}

}  // namespace
}  // namespace hopsim
