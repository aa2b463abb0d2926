// Rendering library tests. The picture checks use images decoded from PNG
// files, as users get them: a fixed synthetic robot (red box body, capsule
// leg and slider, a sphere foot) seen by the monopod's camera. Comparisons
// between renders use the pixels directly.

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>
#include <vector>

#include "hopsim/core/errors.hpp"
#include "hopsim/render/frame_recorder.hpp"
#include "hopsim/render/frame_writer.hpp"
#include "hopsim/render/offscreen_context.hpp"
#include "hopsim/render/png_image.hpp"
#include "hopsim/render/renderer.hpp"
#include "hopsim/render/terrain_mesh.hpp"

namespace hopsim {
namespace {

// A test viewpoint: the reference code's monopod framing, written here
// because these tests draw synthetic scenes without robot files.
hopsim::CameraRig test_rig() { return {true, {0.6, -3.26, 0.8}, {101.0, -6.5, 0.0}}; }

namespace fs = std::filesystem;

constexpr int kWidth = 320;   // px; small keeps the sanitizer build quick
constexpr int kHeight = 240;  // px
const Vec3 kBodyCenter{0, 0, 1};  // m

Scene robot_scene() {
  Scene scene;
  scene.time = 0.5;
  scene.shapes.push_back(
      {ShapeKind::Box, {0.8, 0.1, 0.1}, {kBodyCenter, {1, 0, 0, 0}}, {0.85f, 0.2f, 0.15f, 1}});
  scene.shapes.push_back(
      {ShapeKind::Capsule, {0.03, 0.45, 0}, {{0, 0, 0.7}, {1, 0, 0, 0}}, {0.3f, 0.35f, 0.8f, 1}});
  scene.shapes.push_back(
      {ShapeKind::Capsule, {0.018, 0.4, 0}, {{0, 0, 0.3}, {1, 0, 0, 0}}, {0.8f, 0.8f, 0.3f, 1}});
  scene.shapes.push_back(
      {ShapeKind::Sphere, {0.03, 0, 0}, {{0, 0, 0.05}, {1, 0, 0, 0}}, {0.2f, 0.2f, 0.2f, 1}});
  scene.focus = kBodyCenter;
  return scene;
}

// The same camera with nothing in front of it.
Scene empty_scene() {
  Scene scene = robot_scene();
  scene.shapes.clear();
  return scene;
}

RenderOptions small_options(bool textures = true, bool shadows = true) {
  RenderOptions options;
  options.width = kWidth;
  options.height = kHeight;
  options.textures = textures;
  options.shadows = shadows;
  return options;
}

// A fresh, empty directory per test, removed afterwards.
class TemporaryDirectory {
 public:
  TemporaryDirectory() {
    // Named after the running test, or the suite while it is being set up.
    const auto* unit_test = ::testing::UnitTest::GetInstance();
    std::string name = unit_test->current_test_suite() != nullptr
                           ? unit_test->current_test_suite()->name()
                           : "suite";
    if (const auto* test = unit_test->current_test_info()) name += std::string("_") + test->name();
    path_ = fs::temp_directory_path() /
            ("hopsim_render_test_" + std::to_string(getpid()) + "_" + name);
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TemporaryDirectory() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  std::string operator/(const std::string& name) const { return (path_ / name).string(); }
  std::string string() const { return path_.string(); }

 private:
  fs::path path_;
};

std::vector<char> file_bytes(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
}

struct Pixel {
  int r, g, b;
  int sum() const { return r + g + b; }
  bool operator==(const Pixel&) const = default;
};

Pixel pixel_at(const RgbImage& image, int x, int y) {
  const std::size_t at = (static_cast<std::size_t>(y) * image.width + x) * 3;
  return {image.pixels[at], image.pixels[at + 1], image.pixels[at + 2]};
}

Pixel pixel_at(const RgbImage& image, const PixelPoint& point) {
  return pixel_at(image, static_cast<int>(point.x), static_cast<int>(point.y));
}

// Mean colour of one image row.
Pixel row_mean(const RgbImage& image, int y) {
  long r = 0, g = 0, b = 0;
  for (int x = 0; x < image.width; ++x) {
    const Pixel p = pixel_at(image, x, y);
    r += p.r;
    g += p.g;
    b += p.b;
  }
  return {static_cast<int>(r / image.width), static_cast<int>(g / image.width),
          static_cast<int>(b / image.width)};
}

// Renders, writes a PNG, decodes it: every image check goes through a file.
RgbImage render_through_png(Renderer& renderer, const Scene& scene, const std::string& path) {
  write_png(path, renderer.width(), renderer.height(),
            renderer.render(scene, camera_for(test_rig(), scene)));
  return read_png(path);
}

// The default-looking frames most tests inspect, rendered once.
class RenderedFrames : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    directory_ = new TemporaryDirectory();
    Renderer textured(small_options());
    robot_ = new RgbImage(render_through_png(textured, robot_scene(), *directory_ / "robot.png"));
    empty_ = new RgbImage(render_through_png(textured, empty_scene(), *directory_ / "empty.png"));
    Renderer shadowless(small_options(true, false));
    robot_without_shadows_ = new RgbImage(
        render_through_png(shadowless, robot_scene(), *directory_ / "robot_noshadow.png"));
    Renderer flat(small_options(false, true));
    robot_without_textures_ = new RgbImage(
        render_through_png(flat, robot_scene(), *directory_ / "robot_notextures.png"));
  }
  static void TearDownTestSuite() {
    delete robot_;
    delete empty_;
    delete robot_without_shadows_;
    delete robot_without_textures_;
    delete directory_;
  }
  static PixelPoint project(const Vec3& world) {
    const auto point = project_to_pixel(camera_for(test_rig(), robot_scene()), kWidth, kHeight, world);
    EXPECT_TRUE(point.has_value());
    return point.value_or(PixelPoint{});
  }

  static inline TemporaryDirectory* directory_ = nullptr;
  static inline RgbImage* robot_ = nullptr;
  static inline RgbImage* empty_ = nullptr;
  static inline RgbImage* robot_without_shadows_ = nullptr;
  static inline RgbImage* robot_without_textures_ = nullptr;
};

TEST_F(RenderedFrames, HaveTheRequestedSize) {
  EXPECT_EQ(robot_->width, kWidth);
  EXPECT_EQ(robot_->height, kHeight);
  EXPECT_EQ(robot_->pixels.size(), static_cast<std::size_t>(kWidth) * kHeight * 3);
}

TEST_F(RenderedFrames, AreNotFlat) {
  std::set<int> colours;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const Pixel p = pixel_at(*robot_, x, y);
      colours.insert((p.r << 16) | (p.g << 8) | p.b);
    }
  }
  EXPECT_GT(colours.size(), 1000u);
}

TEST_F(RenderedFrames, ShowSkyAboveAndGroundBelow) {
  for (int y : {2, kHeight / 8}) {
    const Pixel sky = row_mean(*robot_, y);
    EXPECT_GT(sky.b, sky.r + 30) << "row " << y;
    EXPECT_GT(sky.b, 150) << "row " << y;
  }
  for (int y : {kHeight - 1, kHeight - kHeight / 8}) {
    const Pixel ground = row_mean(*robot_, y);
    EXPECT_GT(ground.r, ground.b + 30) << "row " << y;  // light brown
    EXPECT_GT(ground.r, 120) << "row " << y;
  }
}

TEST_F(RenderedFrames, ShowTheBoxColourWhereItsCentreProjects) {
  const PixelPoint centre = project(kBodyCenter);
  ASSERT_GE(centre.x, 0);
  ASSERT_LT(centre.x, kWidth);
  ASSERT_GE(centre.y, 0);
  ASSERT_LT(centre.y, kHeight);
  const Pixel box = pixel_at(*robot_, centre);
  EXPECT_GT(box.r, 60);
  EXPECT_GT(box.r, 2 * box.g);
  EXPECT_GT(box.r, 2 * box.b);
  // Without the robot the same pixel is ground, not red.
  const Pixel ground = pixel_at(*empty_, centre);
  EXPECT_LT(ground.r, 2 * ground.g);
}

TEST_F(RenderedFrames, DarkenTheGroundUnderTheBodysShadow) {
  const PixelPoint shadow = project(shadow_on_ground(kBodyCenter));
  const Pixel shaded = pixel_at(*robot_, shadow);
  const Pixel bare = pixel_at(*empty_, shadow);
  EXPECT_LT(shaded.sum(), bare.sum() * 3 / 4) << "shadow pixel " << shadow.x << "," << shadow.y;
  // The shadow pixel is ground, away from the robot itself.
  const PixelPoint body = project(kBodyCenter);
  EXPECT_GT(std::abs(shadow.x - body.x) + std::abs(shadow.y - body.y), 20.0);
}

TEST_F(RenderedFrames, WithoutShadowsLeaveTheGroundUntouched) {
  const PixelPoint shadow = project(shadow_on_ground(kBodyCenter));
  EXPECT_EQ(pixel_at(*robot_without_shadows_, shadow), pixel_at(*empty_, shadow));
  // The robot itself is still drawn.
  EXPECT_EQ(pixel_at(*robot_without_shadows_, project(kBodyCenter)),
            pixel_at(*robot_, project(kBodyCenter)));
}

TEST_F(RenderedFrames, WithoutTexturesDiffer) {
  EXPECT_NE(robot_without_textures_->pixels, robot_->pixels);
  // Flat ground: the bottom row is one colour.
  std::set<int> colours;
  for (int x = 0; x < kWidth; ++x) {
    const Pixel p = pixel_at(*robot_without_textures_, x, kHeight - 1);
    colours.insert((p.r << 16) | (p.g << 8) | p.b);
  }
  EXPECT_EQ(colours.size(), 1u);
  const PixelPoint body = project(kBodyCenter);
  EXPECT_GT(pixel_at(*robot_without_textures_, body).r, 2 * pixel_at(*robot_without_textures_, body).g);
}

TEST(Renderer, TwoRenderersGiveIdenticalPngBytes) {
  TemporaryDirectory directory;
  // Both alive at once and used alternately: contexts must not interfere.
  Renderer first(small_options());
  Renderer second(small_options());
  Scene moved = robot_scene();
  moved.focus = {0.37, 0.1, 1.05};
  for (int round = 0; round < 2; ++round) {
    const Scene& scene = round == 0 ? robot_scene() : moved;
    const std::string a = directory / ("first" + std::to_string(round) + ".png");
    const std::string b = directory / ("second" + std::to_string(round) + ".png");
    render_through_png(first, scene, a);
    render_through_png(second, scene, b);
    EXPECT_EQ(file_bytes(a), file_bytes(b)) << "round " << round;
  }
  EXPECT_NE(file_bytes(directory / "first0.png"), file_bytes(directory / "first1.png"));
}

TEST(Renderer, CachedSkyMatchesASkyDrawnInTheFrame) {
  Renderer renderer(small_options());
  const Scene opaque = robot_scene();
  Scene with_glass = opaque;  // a translucent shape makes the renderer draw the sky itself
  with_glass.shapes.push_back(
      {ShapeKind::Sphere, {0.1, 0, 0}, {{0, -10, 1}, {1, 0, 0, 0}}, {1, 1, 1, 0.5f}});  // behind the camera
  const Camera camera = camera_for(test_rig(), opaque);
  EXPECT_EQ(renderer.render(opaque, camera), renderer.render(with_glass, camera));

  // Turning the camera redraws the cached sky: same pixels as a fresh renderer.
  Camera turned = camera;
  turned.hpr = {80, -3, 0};
  const auto after_turn = renderer.render(opaque, turned);
  Renderer fresh(small_options());
  EXPECT_EQ(after_turn, fresh.render(opaque, turned));
  EXPECT_NE(after_turn, renderer.render(opaque, camera));
}

TEST(Renderer, GroundTextureIsFixedToTheWorld) {
  Renderer renderer(small_options(true, false));
  const Scene scene = empty_scene();
  auto render_from_x = [&](double x) {
    Camera camera = camera_for(test_rig(), scene);
    camera.xyz[0] += x;
    return renderer.render(scene, camera);
  };
  auto mean_difference = [](const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
    double sum = 0;
    for (std::size_t i = 0; i < a.size(); ++i) sum += std::abs(int(a[i]) - int(b[i]));
    return sum / a.size();
  };
  const auto start = render_from_x(0);
  // Half a tile: light and dark squares swap under the camera.
  EXPECT_GT(mean_difference(start, render_from_x(0.5)), 10.0);
  // A whole texture repeat (1 m): the same view again.
  EXPECT_LT(mean_difference(start, render_from_x(1.0)), 1.0);
}

// A planar robot's terrain as the terrain module builds it (0.02 m along x,
// two rows at y = +-0.5, continued sideways when drawn): flat, a 0.3 m step
// up at x = 1, then a pit 2 m deep from x = 2 to 2.6, to x = 30.
std::shared_ptr<const HeightGrid> step_and_pit_ground() {
  auto grid = std::make_shared<HeightGrid>();
  grid->x0 = -10;
  grid->dx = 0.02;
  grid->nx = 2001;
  grid->y0 = -0.5;
  grid->dy = 1.0;
  grid->ny = 2;
  for (int j = 0; j < grid->ny; ++j) {
    for (int i = 0; i < grid->nx; ++i) {
      double z = i >= 550 ? 0.3 : 0.0;      // x = 1
      if (i >= 600 && i < 630) z -= 2.0;  // x = 2 .. 2.6
      grid->z.push_back(z);
    }
  }
  return grid;
}

constexpr double kPlateau = 0.3;  // m
const Vec3 kBoxOverPlateau{1.8, 0.5, 0.8};

// A box above the plateau, seen from the low side so the risers face the camera.
Scene terrain_scene(bool with_ground, bool with_box = true) {
  Scene scene;
  if (with_box) {
    scene.shapes.push_back(
        {ShapeKind::Box, {0.3, 0.3, 0.3}, {kBoxOverPlateau, {1, 0, 0, 0}}, {0.2f, 0.7f, 0.3f, 1}});
  }
  scene.focus = {0.5, 0, 0.5};
  if (with_ground) scene.ground = step_and_pit_ground();
  return scene;
}

Camera terrain_camera() { return camera_for({false, {-1.0, -2.5, 1.6}, {40.0, -25.0, 0.0}}, Scene{}); }

class TerrainFrames : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    directory_ = new TemporaryDirectory();
    Renderer textured(small_options());
    const auto through_png = [](Renderer& renderer, const Scene& scene, const std::string& name) {
      const std::string path = *directory_ / name;
      write_png(path, renderer.width(), renderer.height(), renderer.render(scene, terrain_camera()));
      return new RgbImage(read_png(path));
    };
    terrain_ = through_png(textured, terrain_scene(true), "terrain.png");
    flat_ = through_png(textured, terrain_scene(false), "flat.png");
    bare_terrain_ = through_png(textured, terrain_scene(true, false), "bare_terrain.png");
    Renderer plain(small_options(false, true));
    plain_terrain_ = through_png(plain, terrain_scene(true), "terrain_notextures.png");
  }
  static void TearDownTestSuite() {
    delete terrain_;
    delete flat_;
    delete bare_terrain_;
    delete plain_terrain_;
    delete directory_;
  }
  // The pixel a world point projects to; fails the test if it is off the image.
  static PixelPoint project(const Vec3& world) {
    const auto point = project_to_pixel(terrain_camera(), kWidth, kHeight, world);
    EXPECT_TRUE(point && point->x >= 0 && point->x < kWidth && point->y >= 0 && point->y < kHeight)
        << world.transpose();
    return point.value_or(PixelPoint{});
  }
  // Mean brightness (r + g + b) over points x, y = -2 .. 0, z.
  static double mean_brightness_along_y(const RgbImage& image, double x, double z) {
    double sum = 0;
    int count = 0;
    for (double y = -2; y <= 0; y += 0.05, ++count) sum += pixel_at(image, project({x, y, z})).sum();
    return sum / count;
  }

  static inline TemporaryDirectory* directory_ = nullptr;
  static inline RgbImage* terrain_ = nullptr;
  static inline RgbImage* flat_ = nullptr;
  static inline RgbImage* bare_terrain_ = nullptr;
  static inline RgbImage* plain_terrain_ = nullptr;
};

TEST_F(TerrainFrames, ShowTheRiserAndThePitWallDarkerThanTheTreads) {
  // Both face -x, away from the light: shaded as a shadow is.
  const double lower_tread = mean_brightness_along_y(*terrain_, 0.7, 0.0);
  const double plateau = mean_brightness_along_y(*terrain_, 1.4, kPlateau);
  const double riser = mean_brightness_along_y(*terrain_, 0.99, kPlateau / 2);
  const double pit_wall = mean_brightness_along_y(*terrain_, 2.595, 0.2);
  EXPECT_LT(riser, 0.7 * lower_tread);
  EXPECT_LT(riser, 0.7 * plateau);
  EXPECT_LT(pit_wall, 0.7 * plateau);
  // Where the flat ground shows its texture unshaded.
  EXPECT_LT(riser, 0.7 * mean_brightness_along_y(*flat_, 0.99, 0.0));
}

TEST_F(TerrainFrames, ShadeLevelGroundLikeTheFlatGroundAndRisersAsAShadow) {
  // Without textures the shading is the only change to the flat colour.
  const auto expect_colour = [&](const Vec3& world, float shade) {
    const Pixel p = pixel_at(*plain_terrain_, project(world));
    EXPECT_NEAR(p.r, 255 * kFlatGroundColor[0] * shade, 1.5) << world.transpose();
    EXPECT_NEAR(p.g, 255 * kFlatGroundColor[1] * shade, 1.5) << world.transpose();
    EXPECT_NEAR(p.b, 255 * kFlatGroundColor[2] * shade, 1.5) << world.transpose();
  };
  expect_colour({0.5, -1, 0}, 1.0f);
  expect_colour({1.5, -1, kPlateau}, 1.0f);
  expect_colour({0.99, -1, kPlateau / 2}, kShadowIntensity);
}

TEST_F(TerrainFrames, MatchTheFlatGroundAwayFromTheFeatures) {
  // The level ground before the step, away from the box's shadow: the same
  // texture, shading and fog as the flat ground.
  int compared = 0, max_difference = 0;
  for (double x = -3; x <= 0.6; x += 0.2) {
    for (double y = -2; y <= 4; y += 0.2) {
      const auto point = project_to_pixel(terrain_camera(), kWidth, kHeight, {x, y, 0});
      if (!point || point->x < 0 || point->x >= kWidth || point->y < 0 || point->y >= kHeight) continue;
      const Pixel a = pixel_at(*terrain_, *point), b = pixel_at(*flat_, *point);
      max_difference = std::max({max_difference, std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
      ++compared;
    }
  }
  EXPECT_GT(compared, 100);
  EXPECT_LE(max_difference, 2);
  // The step's region does differ.
  double difference = 0;
  int count = 0;
  for (double y = -2; y <= 0; y += 0.05, ++count) {
    const PixelPoint at = project({0.99, y, kPlateau / 2});
    difference += std::abs(pixel_at(*terrain_, at).sum() - pixel_at(*flat_, at).sum());
  }
  EXPECT_GT(difference / count, 60);
}

TEST_F(TerrainFrames, CastTheBoxsShadowOntoThePlateau) {
  const Vec3 light = toward_light();
  const Vec3 on_plateau = kBoxOverPlateau - light * ((kBoxOverPlateau.z() - kPlateau) / light.z());
  const PixelPoint shadow = project(on_plateau);
  EXPECT_LT(pixel_at(*terrain_, shadow).sum(), 0.75 * pixel_at(*bare_terrain_, shadow).sum());
  // Not where it would fall on flat ground: that spot lies under the
  // plateau, and its pixel shows the riser, as without the box.
  const PixelPoint flat_spot = project(shadow_on_ground(kBoxOverPlateau));
  EXPECT_EQ(pixel_at(*terrain_, flat_spot), pixel_at(*bare_terrain_, flat_spot));
  EXPECT_LT(pixel_at(*flat_, flat_spot).sum(), 0.75 * pixel_at(*bare_terrain_, shadow).sum());
}

TEST(Renderer, TerrainFramesDependOnTheSceneAndCameraOnly) {
  // Frames depend on the scene and camera only: a renderer that drew the
  // terrain from elsewhere first gives the same pixels as a fresh one.
  Renderer travelled(small_options());
  Renderer fresh(small_options());
  const Scene scene = terrain_scene(true);
  Camera far_away = terrain_camera();
  far_away.xyz[0] += 17.3;
  travelled.render(scene, far_away);
  EXPECT_EQ(travelled.render(scene, terrain_camera()), fresh.render(scene, terrain_camera()));
  // The flat ground again once the scene has no terrain.
  EXPECT_EQ(travelled.render(terrain_scene(false), terrain_camera()),
            fresh.render(terrain_scene(false), terrain_camera()));
}

TEST(Renderer, MissingTextureIsAnEnvironmentErrorNamingTheFile) {
  TemporaryDirectory directory;
  RenderOptions options = small_options();
  options.textures_dir = directory.string();
  try {
    Renderer renderer(options);
    FAIL() << "expected EnvironmentError";
  } catch (const EnvironmentError& error) {
    EXPECT_NE(std::string(error.what()).find(directory / "ground.png"), std::string::npos)
        << error.what();
  }
  options.textures = false;  // --no-textures needs no files
  EXPECT_NO_THROW(Renderer{options});
}

TEST(OffscreenContext, RejectsSizesItCannotAllocate) {
  EXPECT_THROW(OffscreenContext(8, 480), InputError);
  EXPECT_THROW(OffscreenContext(640, 0), InputError);
  EXPECT_THROW(OffscreenContext(100000, 100000), InputError);
  EXPECT_NO_THROW(OffscreenContext(16, 16));
}

TEST(FrameRecorder, ParsesSizesAndRejectsBadOnes) {
  EXPECT_EQ(FrameRecorder::parse_size("640x480"), (std::pair{640, 480}));
  EXPECT_EQ(FrameRecorder::parse_size("16x16"), (std::pair{16, 16}));
  for (const char* bad : {"0x0", "abc", "640x", "x480", "640*480", "640x480x3", "-640x480",
                          "+640x480", "640 x480", "15x480", "", "99999999999x1"}) {
    EXPECT_THROW(FrameRecorder::parse_size(bad), InputError) << bad;
  }
  try {
    FrameRecorder::parse_size("100000x100000");
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    const std::string message = error.what();
    EXPECT_EQ(message.rfind("--size 100000x100000: OSMesa cannot allocate that framebuffer "
                            "(allowed 16x16 .. ", 0),
              0u)
        << message;
  }
}

TEST(FrameRecorder, ValidateRejectsBadOptionsBeforeWritingAnything) {
  TemporaryDirectory directory;
  FrameRecorderOptions options;
  options.frames_dir = directory / "frames";
  for (double fps : {0.0, -1.0, 1001.0, std::nan(""), HUGE_VAL}) {
    options.fps = fps;
    EXPECT_THROW(FrameRecorder::validate(options), InputError) << fps;
  }
  options.fps = 30;
  options.width = 10;
  EXPECT_THROW(FrameRecorder::validate(options), InputError);
  options.width = 640;
  options.video_path = directory / "run.avi";
  EXPECT_THROW(FrameRecorder::validate(options), InputError);
  options.video_path = directory / "run.mp4";
  options.width = 641;  // H.264 needs even sides
  EXPECT_THROW(FrameRecorder::validate(options), InputError);
  options.width = 640;
  options.video_path.clear();
  options.textures_dir = directory / "no_textures_here";
  EXPECT_THROW(FrameRecorder::validate(options), EnvironmentError);
  EXPECT_FALSE(fs::exists(directory / "frames")) << "validate wrote before failing";
}

TEST(FrameRecorder, ValidateCreatesTheFramesDirectoryAndRefusesANonEmptyOne) {
  TemporaryDirectory directory;
  FrameRecorderOptions options;
  options.frames_dir = directory / "deep/er/frames";
  FrameRecorder::validate(options);
  EXPECT_TRUE(fs::is_directory(options.frames_dir));
  FrameRecorder::validate(options);  // empty: fine

  std::ofstream(options.frames_dir + "/old.png") << "x";
  try {
    FrameRecorder::validate(options);
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()),
              "--frames " + options.frames_dir + ": directory is not empty (use --overwrite)");
  }
  options.overwrite = true;
  EXPECT_NO_THROW(FrameRecorder::validate(options));

  std::ofstream(directory / "a_file") << "x";
  options.frames_dir = directory / "a_file/frames";  // parent is a file
  EXPECT_THROW(FrameRecorder::validate(options), EnvironmentError);
}

TEST(FrameRecorder, VideoNeedsFfmpegOnPath) {
  const char* saved = std::getenv("PATH");
  const std::string path = saved != nullptr ? saved : "";
  setenv("PATH", "/nonexistent", 1);
  try {
    FrameWriter::check_ffmpeg_available();
    ADD_FAILURE() << "expected EnvironmentError";
  } catch (const EnvironmentError& error) {
    EXPECT_STREQ(error.what(), "--video: ffmpeg not found on PATH");
  }
  setenv("PATH", path.c_str(), 1);
}

TEST(FrameRecorder, CountsFramesAsDurationTimesFps) {
  EXPECT_EQ(FrameRecorder::frame_count(2.0, 30), 60);
  EXPECT_EQ(FrameRecorder::frame_count(1.0, 29.97), 29);
  EXPECT_EQ(FrameRecorder::frame_count(0.1 * 3, 10), 3);  // 0.30000000000000004 * 10
  EXPECT_EQ(FrameRecorder::frame_count(0.7, 10), 7);      // 6.999999999999999 without the slack
  EXPECT_EQ(FrameRecorder::frame_count(0, 30), 0);
}

// Steps a fake run the way a robot executable does and counts the frames.
int record_fake_run(const FrameRecorderOptions& options, double step) {
  FrameRecorder::validate(options);
  FrameRecorder recorder(options);
  Scene scene = robot_scene();
  const auto steps = static_cast<long>(std::llround(options.duration / step));
  for (long k = 0; k <= steps; ++k) {  // every state, the final one included
    const double t = k * step;
    scene.time = t;
    scene.focus[0] = 0.3 * t;
    while (recorder.due(t, step)) recorder.record(scene);
  }
  const FrameStats stats = recorder.finish();
  EXPECT_GT(stats.render_s, 0);
  EXPECT_GT(stats.encode_s, 0);
  return stats.frames;
}

TEST(FrameRecorder, ATwoSecondRunAtThirtyFpsWritesSixtyFrames) {
  TemporaryDirectory directory;
  FrameRecorderOptions options;
  options.frames_dir = directory / "frames";
  options.width = 32;
  options.height = 24;
  options.fps = 30;
  options.duration = 2.0;
  EXPECT_EQ(record_fake_run(options, 0.001), 60);
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(options.frames_dir)) {
    names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  ASSERT_EQ(names.size(), 60u);
  EXPECT_EQ(names.front(), "frame_000001.png");
  EXPECT_EQ(names.back(), "frame_000060.png");
  EXPECT_EQ(read_png(options.frames_dir + "/frame_000060.png").width, 32);
}

TEST(FrameRecorder, FrameTimingIsRobustToTheStepSize) {
  TemporaryDirectory directory;
  FrameRecorderOptions options;
  options.width = 16;
  options.height = 16;
  options.duration = 2.0;
  int run = 0;
  // Steps equal to, coarser than and not dividing the frame interval.
  for (double step : {1.0 / 30, 0.004, 0.0007, 0.05}) {
    options.frames_dir = directory / ("run" + std::to_string(run++));
    EXPECT_EQ(record_fake_run(options, step), 60) << "step " << step;
  }
}

TEST(FrameRecorder, WritesAnMp4WhenAsked) {
  try {
    FrameWriter::check_ffmpeg_available();
  } catch (const EnvironmentError&) {
    GTEST_SKIP() << "ffmpeg not on PATH";
  }
  TemporaryDirectory directory;
  FrameRecorderOptions options;
  options.video_path = directory / "run.mp4";
  options.width = 64;
  options.height = 48;
  options.duration = 0.5;
  EXPECT_EQ(record_fake_run(options, 0.01), 15);
  EXPECT_GT(fs::file_size(options.video_path), 0u);
  EXPECT_EQ(std::distance(fs::directory_iterator(directory.string()), {}), 1) << "no temporary left";
  // Through a link: the link stays, its target gets the video.
  fs::create_symlink("target.mp4", directory / "link.mp4");
  options.video_path = directory / "link.mp4";
  EXPECT_EQ(record_fake_run(options, 0.01), 15);
  EXPECT_TRUE(fs::is_symlink(options.video_path));
  EXPECT_GT(fs::file_size(directory / "target.mp4"), 0u);
  EXPECT_EQ(std::distance(fs::directory_iterator(directory.string()), {}), 3);
}

TEST(FrameWriter, AFailedVideoLeavesNothingBehind) {
  try {
    FrameWriter::check_ffmpeg_available();
  } catch (const EnvironmentError&) {
    GTEST_SKIP() << "ffmpeg not on PATH";
  }
  TemporaryDirectory directory;
  FrameWriterOptions options;
  options.video_path = directory / "run.mp4";
  options.width = 64;
  options.height = 48;
  {
    FrameWriter writer(options);
    writer.submit(std::vector<std::uint8_t>(64 * 48 * 3, 90));
  }  // destroyed unfinished: a failed run
  EXPECT_EQ(std::distance(fs::directory_iterator(directory.string()), {}), 0);
  options.video_path = directory / "missing/run.mp4";
  try {
    FrameWriter writer(options);
    FAIL() << "expected EnvironmentError";
  } catch (const EnvironmentError& error) {
    EXPECT_EQ(std::string(error.what()).rfind("--video " + options.video_path, 0), 0u) << error.what();
  }
}

TEST(FrameWriter, WriterErrorsSurfaceAsEnvironmentErrors) {
  TemporaryDirectory directory;
  FrameWriterOptions options;
  options.frames_dir = directory / "gone";
  options.width = 16;
  options.height = 16;
  FrameWriter writer(options);  // the directory does not exist: every write fails
  const std::vector<std::uint8_t> frame(16 * 16 * 3, 128);
  bool thrown = false;
  try {
    for (int i = 0; i < 50; ++i) writer.submit(frame);
  } catch (const EnvironmentError&) {
    thrown = true;  // a later submit may already see the failure
  }
  if (!thrown) {
    EXPECT_THROW(writer.finish(), EnvironmentError);
  }
}

}  // namespace
}  // namespace hopsim
