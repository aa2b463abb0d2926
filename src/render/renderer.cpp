#include "hopsim/render/renderer.hpp"

// glGenerateMipmap is GL 3.0; libOSMesa exports it, so a prototype is enough.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <numbers>

#include "hopsim/core/errors.hpp"
#include "hopsim/render/png_image.hpp"

#ifndef HOPSIM_SOURCE_DIR
#error "HOPSIM_SOURCE_DIR must name the source tree (set by CMake)"
#endif

namespace hopsim {

namespace {

// ---- Look of the scene -----------------------------------------------------

constexpr double kNearPlane = 0.1;    // m
constexpr double kFarPlane = 100.0;   // m
constexpr double kViewScale = 0.8;    // tan(half field of view) across the wider side, as drawstuff
// Direction towards the light (any length). From behind the default camera's
// right shoulder, so the faces the camera sees are lit and shadows fall
// back-left of the robot, in view.
const Vec3 kTowardLight(1.0, -0.5, 1.2);
constexpr float kShadowIntensity = 0.5f;  // ground brightness inside a shadow, 0..1
constexpr double kGroundTile = 1.0;       // m, one repeat of ground.png
constexpr double kGroundHalfSize = 150.0; // m, ground reaches past the far plane
constexpr int kGroundCells = 24;          // per side; keeps per-vertex fog and clipping accurate
constexpr double kSkyRadius = 50.0;       // m, dome around the eye, inside the far plane
constexpr double kSkyRepeats = 2.0;       // sky.png repeats around the horizon
constexpr float kFogStart = 30.0f;        // m, distance where the ground starts to fade into haze
constexpr float kFogEnd = 95.0f;          // m, fully haze just before the ground is clipped
constexpr std::array<float, 4> kFlatGroundColor{0.5f, 0.5f, 0.3f, 1.0f};  // drawstuff's -notex ground
constexpr std::array<float, 4> kPlainSkyColor{0.25f, 0.55f, 0.95f, 1.0f};
constexpr int kRoundSlices = 32;       // segments around capsules, cylinders and spheres
constexpr int kHemisphereStacks = 8;   // rings from a cap's equator to its pole
constexpr int kSphereStacks = 16;      // rings from pole to pole

// ---- Small matrix algebra (row-major, column vectors) -----------------------

using Matrix4 = std::array<double, 16>;  // element (row, column) at [row * 4 + column]

Matrix4 identity_matrix() {
  Matrix4 m{};
  m[0] = m[5] = m[10] = m[15] = 1;
  return m;
}

Matrix4 multiply(const Matrix4& a, const Matrix4& b) {
  Matrix4 product{};
  for (int row = 0; row < 4; ++row) {
    for (int column = 0; column < 4; ++column) {
      double sum = 0;
      for (int k = 0; k < 4; ++k) sum += a[row * 4 + k] * b[k * 4 + column];
      product[row * 4 + column] = sum;
    }
  }
  return product;
}

// Right-handed rotation about a coordinate axis (0 = x, 1 = y, 2 = z), as glRotate.
Matrix4 axis_rotation(int axis, double degrees) {
  const double radians = degrees * std::numbers::pi / 180.0;
  const double c = std::cos(radians);
  const double s = std::sin(radians);
  const int i = (axis + 1) % 3;
  const int j = (axis + 2) % 3;
  Matrix4 m = identity_matrix();
  m[i * 4 + i] = c;
  m[i * 4 + j] = -s;
  m[j * 4 + i] = s;
  m[j * 4 + j] = c;
  return m;
}

Matrix4 translation(const Vec3& offset) {
  Matrix4 m = identity_matrix();
  m[3] = offset[0];
  m[7] = offset[1];
  m[11] = offset[2];
  return m;
}

// drawstuff's viewpoint: heading turns about world z (0 looks along +x, 90
// along +y), pitch tilts the view (negative looks down), roll turns about the
// view axis; the two fixed quarter turns map drawstuff's "x forward, z up"
// onto OpenGL's eye frame ("-z forward, y up").
Matrix4 view_matrix(const Camera& camera) {
  Matrix4 m = multiply(axis_rotation(2, 90), axis_rotation(1, 90));
  m = multiply(m, axis_rotation(0, camera.hpr[2]));
  m = multiply(m, axis_rotation(1, camera.hpr[1]));
  m = multiply(m, axis_rotation(2, -camera.hpr[0]));
  return multiply(m, translation({-camera.xyz[0], -camera.xyz[1], -camera.xyz[2]}));
}

// A symmetric frustum whose wider side spans +-kViewScale at unit distance.
Matrix4 projection_matrix(int width, int height) {
  double half_width = kViewScale;
  double half_height = kViewScale;
  if (width >= height) {
    half_height *= static_cast<double>(height) / width;
  } else {
    half_width *= static_cast<double>(width) / height;
  }
  Matrix4 m{};
  m[0] = 1.0 / half_width;
  m[5] = 1.0 / half_height;
  m[10] = -(kFarPlane + kNearPlane) / (kFarPlane - kNearPlane);
  m[11] = -2.0 * kFarPlane * kNearPlane / (kFarPlane - kNearPlane);
  m[14] = -1.0;
  return m;
}

std::array<double, 16> column_major(const Matrix4& m) {
  std::array<double, 16> columns{};
  for (int row = 0; row < 4; ++row) {
    for (int column = 0; column < 4; ++column) columns[column * 4 + row] = m[row * 4 + column];
  }
  return columns;
}

// ODE's quaternion, body to world, normalised so that slightly drifted
// quaternions from a log still give a rotation.
Rotation rotation_of_unit(const Quaternion& q) {
  double norm = std::sqrt(q.w() * q.w() + q.x() * q.x() + q.y() * q.y() + q.z() * q.z());
  if (!(norm > 0)) norm = 1;
  return rotation_from_quaternion(Quaternion(q.w() / norm, q.x() / norm, q.y() / norm, q.z() / norm));
}

// ---- Meshes -------------------------------------------------------------------

// Indexed triangles, counter-clockwise seen from outside.
struct Mesh {
  std::vector<float> positions;  // xyz per vertex, m
  std::vector<float> normals;    // xyz per vertex, unit
  std::vector<GLuint> indices;   // three per triangle

  void clear() {
    positions.clear();
    normals.clear();
    indices.clear();
  }
  GLuint vertex_count() const { return static_cast<GLuint>(positions.size() / 3); }
  void add_vertex(double x, double y, double z, double nx, double ny, double nz) {
    positions.insert(positions.end(),
                     {static_cast<float>(x), static_cast<float>(y), static_cast<float>(z)});
    normals.insert(normals.end(),
                   {static_cast<float>(nx), static_cast<float>(ny), static_cast<float>(nz)});
  }
};

void add_box(Mesh& mesh, const Vec3& sides) {
  struct Face {
    int normal_axis;
    double sign;
    int u_axis, v_axis;  // u x v points along the outward normal
  };
  constexpr Face faces[] = {{0, 1, 1, 2}, {0, -1, 2, 1}, {1, 1, 2, 0},
                            {1, -1, 0, 2}, {2, 1, 0, 1}, {2, -1, 1, 0}};
  for (const Face& face : faces) {
    const GLuint first = mesh.vertex_count();
    constexpr double corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    for (const auto& corner : corners) {
      std::array<double, 3> position{};
      std::array<double, 3> normal{};
      position[face.normal_axis] = face.sign * sides[face.normal_axis] / 2;
      position[face.u_axis] = corner[0] * sides[face.u_axis] / 2;
      position[face.v_axis] = corner[1] * sides[face.v_axis] / 2;
      normal[face.normal_axis] = face.sign;
      mesh.add_vertex(position[0], position[1], position[2], normal[0], normal[1], normal[2]);
    }
    mesh.indices.insert(mesh.indices.end(),
                        {first, first + 1, first + 2, first, first + 2, first + 3});
  }
}

// One ring of a surface of revolution about local z.
struct ProfileRing {
  double radius;    // m, distance from the axis
  double z;         // m
  double normal_r;  // normal's radial component
  double normal_z;  // normal's axial component
};

// Rings listed from the bottom (-z) to the top; bands between coincident
// rings are zero-area and invisible, which lets caps have their own normals.
// cos and sin of the slice angles around round shapes; immutable once built.
struct UnitCircle {
  std::array<double, kRoundSlices + 1> cos_of{};
  std::array<double, kRoundSlices + 1> sin_of{};
  UnitCircle() {
    for (int slice = 0; slice <= kRoundSlices; ++slice) {
      const double angle = 2 * std::numbers::pi * slice / kRoundSlices;
      cos_of[slice] = std::cos(angle);
      sin_of[slice] = std::sin(angle);
    }
  }
};

void add_revolution(Mesh& mesh, const std::vector<ProfileRing>& profile) {
  static const UnitCircle circle;
  const GLuint first = mesh.vertex_count();
  const GLuint ring_size = kRoundSlices + 1;  // the seam vertex repeats
  for (const ProfileRing& ring : profile) {
    for (int slice = 0; slice <= kRoundSlices; ++slice) {
      const double c = circle.cos_of[slice];
      const double s = circle.sin_of[slice];
      mesh.add_vertex(ring.radius * c, ring.radius * s, ring.z, ring.normal_r * c,
                      ring.normal_r * s, ring.normal_z);
    }
  }
  for (GLuint ring = 0; ring + 1 < profile.size(); ++ring) {
    for (GLuint slice = 0; slice < static_cast<GLuint>(kRoundSlices); ++slice) {
      const GLuint lower = first + ring * ring_size + slice;
      const GLuint upper = lower + ring_size;
      mesh.indices.insert(mesh.indices.end(),
                          {lower, lower + 1, upper + 1, lower, upper + 1, upper});
    }
  }
}

// Quarter circle of rings from a pole (elevation -90 or +90 deg) to the equator or back.
void add_cap_rings(std::vector<ProfileRing>& profile, double radius, double center_z,
                   int stacks, bool bottom) {
  for (int stack = 0; stack <= stacks; ++stack) {
    const double fraction = static_cast<double>(stack) / stacks;
    const double elevation = bottom ? (fraction - 1) * std::numbers::pi / 2
                                    : fraction * std::numbers::pi / 2;
    const double c = std::cos(elevation);
    const double s = std::sin(elevation);
    profile.push_back({radius * c, center_z + radius * s, c, s});
  }
}

void add_shape_mesh(Mesh& mesh, const Shape& shape) {
  const double radius = shape.size[0];
  const double half_length = shape.size[1] / 2;
  std::vector<ProfileRing> profile;
  switch (shape.kind) {
    case ShapeKind::Box:
      add_box(mesh, shape.size);
      return;
    case ShapeKind::Sphere:
      add_cap_rings(profile, radius, 0, kSphereStacks / 2, true);
      profile.pop_back();  // the equator ring is shared
      add_cap_rings(profile, radius, 0, kSphereStacks / 2, false);
      break;
    case ShapeKind::Capsule:
      add_cap_rings(profile, radius, -half_length, kHemisphereStacks, true);
      add_cap_rings(profile, radius, half_length, kHemisphereStacks, false);
      break;
    case ShapeKind::Cylinder:
      profile = {{0, -half_length, 0, -1},     {radius, -half_length, 0, -1},
                 {radius, -half_length, 1, 0}, {radius, half_length, 1, 0},
                 {radius, half_length, 0, 1},  {0, half_length, 0, 1}};
      break;
  }
  add_revolution(mesh, profile);
}

// Moves a mesh from body to world coordinates.
void transform_to_world(Mesh& mesh, const Pose& pose) {
  const Rotation r = rotation_of_unit(pose.orientation);
  const Vec3& t = pose.position;
  for (std::size_t i = 0; i < mesh.positions.size(); i += 3) {
    const double x = mesh.positions[i], y = mesh.positions[i + 1], z = mesh.positions[i + 2];
    mesh.positions[i] = static_cast<float>(r(0, 0) * x + r(0, 1) * y + r(0, 2) * z + t[0]);
    mesh.positions[i + 1] = static_cast<float>(r(1, 0) * x + r(1, 1) * y + r(1, 2) * z + t[1]);
    mesh.positions[i + 2] = static_cast<float>(r(2, 0) * x + r(2, 1) * y + r(2, 2) * z + t[2]);
    const double nx = mesh.normals[i], ny = mesh.normals[i + 1], nz = mesh.normals[i + 2];
    mesh.normals[i] = static_cast<float>(r(0, 0) * nx + r(0, 1) * ny + r(0, 2) * nz);
    mesh.normals[i + 1] = static_cast<float>(r(1, 0) * nx + r(1, 1) * ny + r(1, 2) * nz);
    mesh.normals[i + 2] = static_cast<float>(r(2, 0) * nx + r(2, 1) * ny + r(2, 2) * nz);
  }
}

// ---- Textures ----------------------------------------------------------------

GLuint upload_texture(const RgbImage& image, GLint wrap_s, GLint wrap_t) {
  GLuint name = 0;
  glGenTextures(1, &name);
  glBindTexture(GL_TEXTURE_2D, name);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, image.width, image.height, 0, GL_RGB,
               GL_UNSIGNED_BYTE, image.pixels.data());
  glGenerateMipmap(GL_TEXTURE_2D);  // far ground would shimmer without mipmaps
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap_s);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap_t);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  // Nearest mip level: a third of the frame time cheaper than trilinear in
  // llvmpipe, and the level seams vanish in the noise of the textures.
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST);
  return name;
}

RgbImage load_texture_image(const std::string& directory, const char* file_name) {
  const std::string path = directory + "/" + file_name;
  RgbImage image = read_png(path);  // EnvironmentError naming the path
  if (image.width < 1 || image.height < 1) {
    throw EnvironmentError(path + ": texture is empty");
  }
  return image;
}

// The sky's colour at the horizon, which is also the haze the ground fades into.
std::array<float, 4> bottom_row_average(const RgbImage& image) {
  std::array<double, 3> sum{};
  const std::size_t row_start = static_cast<std::size_t>(image.height - 1) * image.width * 3;
  for (int x = 0; x < image.width; ++x) {
    for (int channel = 0; channel < 3; ++channel) {
      sum[channel] += image.pixels[row_start + static_cast<std::size_t>(x) * 3 + channel];
    }
  }
  const double scale = 1.0 / (255.0 * image.width);
  return {static_cast<float>(sum[0] * scale), static_cast<float>(sum[1] * scale),
          static_cast<float>(sum[2] * scale), 1.0f};
}

}  // namespace

// ---- Public free functions ----------------------------------------------------

Camera camera_for(const CameraRig& rig, const Scene& scene) {
  Camera camera;
  camera.hpr = rig.hpr;
  camera.xyz = rig.xyz;
  if (rig.follow) {
    for (int axis = 0; axis < 3; ++axis) camera.xyz[axis] += scene.focus[axis];
  }
  return camera;
}

std::optional<PixelPoint> project_to_pixel(const Camera& camera, int width, int height,
                                           const Vec3& world_point) {
  const Matrix4 clip_from_world = multiply(projection_matrix(width, height), view_matrix(camera));
  std::array<double, 4> clip{};
  for (int row = 0; row < 4; ++row) {
    clip[row] = clip_from_world[row * 4 + 0] * world_point[0] +
                clip_from_world[row * 4 + 1] * world_point[1] +
                clip_from_world[row * 4 + 2] * world_point[2] + clip_from_world[row * 4 + 3];
  }
  const double depth = clip[3];  // -z in eye coordinates
  if (!(depth >= kNearPlane && depth <= kFarPlane)) return std::nullopt;
  PixelPoint pixel;
  pixel.x = (clip[0] / depth + 1) / 2 * width;
  pixel.y = (1 - clip[1] / depth) / 2 * height;
  pixel.depth = depth;
  return pixel;
}

Vec3 shadow_on_ground(const Vec3& world_point) {
  const double along = world_point[2] / kTowardLight[2];
  return {world_point[0] - kTowardLight[0] * along, world_point[1] - kTowardLight[1] * along, 0.0};
}

std::string default_textures_dir() { return std::string(HOPSIM_SOURCE_DIR) + "/textures"; }

// ---- Renderer -----------------------------------------------------------------

struct Renderer::GlResources {
  GLuint ground_texture = 0;                       // 0 when textures are off
  GLuint sky_texture = 0;                          // 0 when textures are off
  std::array<float, 4> haze_color = kPlainSkyColor;  // sky at the horizon, ground fades to it
  bool pack_invert = false;                        // GL_MESA_pack_invert: read rows top first

  // The sky dome around the eye, built once.
  std::vector<float> sky_positions;   // xyz, m, relative to the eye
  std::vector<float> sky_texcoords;   // st
  std::vector<GLuint> sky_indices;

  // Rebuilt every frame; kept to reuse their memory.
  std::vector<float> ground_positions;  // xyz, m, world
  std::vector<float> ground_texcoords;  // st, world-fixed
  std::vector<GLuint> ground_indices;
  std::vector<Mesh> shape_meshes;        // one per scene shape, world coordinates
  std::vector<float> shadow_positions;   // xyz on z = 0
  std::vector<float> shadow_texcoords;   // st, same mapping as the ground
  std::vector<std::uint8_t> rgba_rows;   // readback, top row first once flipped

  // The sky depends only on the camera's orientation (the dome moves with
  // the eye), so it is drawn once per orientation and composited into
  // frames wherever nothing else was drawn. Saves a third of a frame.
  std::vector<std::uint8_t> sky_rgb;  // width x height x 3, rows top to bottom
  std::optional<Vec3> sky_hpr;        // deg, orientation sky_rgb was drawn for

  ~GlResources() {
    if (ground_texture != 0) glDeleteTextures(1, &ground_texture);
    if (sky_texture != 0) glDeleteTextures(1, &sky_texture);
  }
};

namespace {

void build_sky_dome(std::vector<float>& positions, std::vector<float>& texcoords,
                    std::vector<GLuint>& indices) {
  // Rings crowd near the horizon, where the camera looks and the cloud
  // texture's mapping (t = 1 - sin(elevation)) bends most. The dome stops
  // just below the horizon: the ground covers the rest, and drawing sky
  // under it would double the fill cost of the lower half of the frame;
  // the clear colour (the same haze) fills any gap at the ground's far edge.
  constexpr double elevations_deg[] = {-2, 0,  2,  4,  6,  9,  12, 16, 20,
                                       25, 30, 38, 46, 55, 65, 77, 90};
  constexpr int slices = 64;
  for (double elevation_deg : elevations_deg) {
    const double elevation = elevation_deg * std::numbers::pi / 180;
    const double t = 1 - std::sin(std::max(elevation, 0.0));  // row 0 of sky.png is the zenith
    for (int slice = 0; slice <= slices; ++slice) {
      const double azimuth = 2 * std::numbers::pi * slice / slices;
      positions.insert(positions.end(),
                       {static_cast<float>(kSkyRadius * std::cos(elevation) * std::cos(azimuth)),
                        static_cast<float>(kSkyRadius * std::cos(elevation) * std::sin(azimuth)),
                        static_cast<float>(kSkyRadius * std::sin(elevation))});
      texcoords.insert(texcoords.end(),
                       {static_cast<float>(kSkyRepeats * slice / slices), static_cast<float>(t)});
    }
  }
  const GLuint ring_size = slices + 1;
  for (GLuint ring = 0; ring + 1 < std::size(elevations_deg); ++ring) {
    for (GLuint slice = 0; slice < static_cast<GLuint>(slices); ++slice) {
      const GLuint lower = ring * ring_size + slice;
      const GLuint upper = lower + ring_size;
      indices.insert(indices.end(), {lower, lower + 1, upper + 1, lower, upper + 1, upper});
    }
  }
}

// The ground is re-centred under the eye in whole tiles, so texture
// coordinates stay small and stay fixed to the world.
Vec3 ground_origin(const Camera& camera) {
  return {std::round(camera.xyz[0] / kGroundTile) * kGroundTile,
          std::round(camera.xyz[1] / kGroundTile) * kGroundTile, 0.0};
}

void build_ground(const Vec3& origin, std::vector<float>& positions, std::vector<float>& texcoords,
                  std::vector<GLuint>& indices) {
  positions.clear();
  texcoords.clear();
  indices.clear();
  const double cell = 2 * kGroundHalfSize / kGroundCells;
  for (int j = 0; j <= kGroundCells; ++j) {
    for (int i = 0; i <= kGroundCells; ++i) {
      const double dx = -kGroundHalfSize + i * cell;
      const double dy = -kGroundHalfSize + j * cell;
      positions.insert(positions.end(), {static_cast<float>(origin[0] + dx),
                                         static_cast<float>(origin[1] + dy), 0.0f});
      texcoords.insert(texcoords.end(),
                       {static_cast<float>(dx / kGroundTile), static_cast<float>(dy / kGroundTile)});
    }
  }
  const GLuint row = kGroundCells + 1;
  for (GLuint j = 0; j < static_cast<GLuint>(kGroundCells); ++j) {
    for (GLuint i = 0; i < static_cast<GLuint>(kGroundCells); ++i) {
      const GLuint corner = j * row + i;
      indices.insert(indices.end(),
                     {corner, corner + 1, corner + row + 1, corner, corner + row + 1, corner + row});
    }
  }
}

void set_material(const Rgba& color) {
  // drawstuff-like: mostly diffuse, soft ambient fill, a faint highlight.
  const GLfloat ambient[] = {color.r * 0.55f, color.g * 0.55f, color.b * 0.55f, color.a};
  const GLfloat diffuse[] = {color.r * 0.75f, color.g * 0.75f, color.b * 0.75f, color.a};
  const GLfloat specular[] = {0.18f, 0.18f, 0.18f, color.a};
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, ambient);
  glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 24.0f);
}

void draw_indexed(GLint components, const float* positions, const float* normals,
                  const float* texcoords, const std::vector<GLuint>& indices) {
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(components, GL_FLOAT, 0, positions);
  if (normals != nullptr) {
    glEnableClientState(GL_NORMAL_ARRAY);
    glNormalPointer(GL_FLOAT, 0, normals);
  } else {
    glDisableClientState(GL_NORMAL_ARRAY);
  }
  if (texcoords != nullptr) {
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glTexCoordPointer(2, GL_FLOAT, 0, texcoords);
  } else {
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
  }
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(indices.size()), GL_UNSIGNED_INT,
                 indices.data());
}

}  // namespace

Renderer::Renderer(const RenderOptions& options)
    : options_(options),
      context_(options.width, options.height),
      gl_(std::make_unique<GlResources>()) {
  if (options_.textures_dir.empty()) options_.textures_dir = default_textures_dir();
  context_.make_current();

  if (options_.textures) {
    const RgbImage ground = load_texture_image(options_.textures_dir, "ground.png");
    const RgbImage sky = load_texture_image(options_.textures_dir, "sky.png");
    gl_->ground_texture = upload_texture(ground, GL_REPEAT, GL_REPEAT);
    gl_->sky_texture = upload_texture(sky, GL_REPEAT, GL_CLAMP_TO_EDGE);
    gl_->haze_color = bottom_row_average(sky);
  }
  build_sky_dome(gl_->sky_positions, gl_->sky_texcoords, gl_->sky_indices);

  const char* extensions = reinterpret_cast<const char*>(glGetString(GL_EXTENSIONS));
  gl_->pack_invert = extensions != nullptr && std::strstr(extensions, "GL_MESA_pack_invert");
  if (gl_->pack_invert) glPixelStorei(GL_PACK_INVERT_MESA, GL_TRUE);  // saves flipping rows

  // State that never changes for this context.
  glViewport(0, 0, options_.width, options_.height);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glFrontFace(GL_CCW);
  glCullFace(GL_BACK);
  glShadeModel(GL_SMOOTH);
  const GLfloat light_ambient[] = {0.55f, 0.55f, 0.55f, 1.0f};
  const GLfloat light_diffuse[] = {1.0f, 1.0f, 1.0f, 1.0f};
  const GLfloat light_specular[] = {1.0f, 1.0f, 1.0f, 1.0f};
  const GLfloat no_global_ambient[] = {0.0f, 0.0f, 0.0f, 1.0f};
  glLightfv(GL_LIGHT0, GL_AMBIENT, light_ambient);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, light_diffuse);
  glLightfv(GL_LIGHT0, GL_SPECULAR, light_specular);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, no_global_ambient);
  glEnable(GL_LIGHT0);
  glFogi(GL_FOG_MODE, GL_LINEAR);
  glFogf(GL_FOG_START, kFogStart);
  glFogf(GL_FOG_END, kFogEnd);
  glFogfv(GL_FOG_COLOR, gl_->haze_color.data());
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
}

Renderer::~Renderer() {
  // Textures belong to this context: delete them while it is current.
  try {
    context_.make_current();
  } catch (...) {
    return;  // nothing can be freed without the context; OSMesa frees it with the context
  }
  gl_.reset();
}

std::vector<std::uint8_t> Renderer::render(const Scene& scene, const Camera& camera) {
  std::vector<std::uint8_t> rgb;
  render(scene, camera, rgb);
  return rgb;
}

namespace {

// Reads the colour buffer as RGBA rows, top row first. With pack_invert,
// GL_PACK_INVERT_MESA (set once per context) already delivers them so.
void read_rgba_top_down(int width, int height, bool pack_invert, std::vector<std::uint8_t>& rgba) {
  const std::size_t row_bytes = static_cast<std::size_t>(width) * 4;
  rgba.resize(row_bytes * height);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  if (pack_invert) return;
  std::vector<std::uint8_t> swap(row_bytes);
  for (int top = 0, bottom = height - 1; top < bottom; ++top, --bottom) {
    std::uint8_t* top_row = rgba.data() + static_cast<std::size_t>(top) * row_bytes;
    std::uint8_t* bottom_row = rgba.data() + static_cast<std::size_t>(bottom) * row_bytes;
    std::memcpy(swap.data(), top_row, row_bytes);
    std::memcpy(top_row, bottom_row, row_bytes);
    std::memcpy(bottom_row, swap.data(), row_bytes);
  }
}

}  // namespace

void Renderer::draw_sky(const Camera& camera) {
  GlResources& gl = *gl_;
  // Only the camera's orientation: the dome is centred on the eye.
  Camera at_origin = camera;
  at_origin.xyz = {0, 0, 0};
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixd(column_major(view_matrix(at_origin)).data());
  glDisable(GL_LIGHTING);
  glDisable(GL_FOG);
  glDisable(GL_CULL_FACE);
  glDisable(GL_DEPTH_TEST);
  glDepthMask(GL_FALSE);
  if (options_.textures) {
    glEnable(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, gl.sky_texture);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    draw_indexed(3, gl.sky_positions.data(), nullptr, gl.sky_texcoords.data(), gl.sky_indices);
  } else {
    glDisable(GL_TEXTURE_2D);
    glColor4fv(kPlainSkyColor.data());
    draw_indexed(3, gl.sky_positions.data(), nullptr, nullptr, gl.sky_indices);
  }
  glDepthMask(GL_TRUE);
}

void Renderer::cache_sky(const Camera& camera) {
  GlResources& gl = *gl_;
  glClearColor(gl.haze_color[0], gl.haze_color[1], gl.haze_color[2], 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  draw_sky(camera);
  read_rgba_top_down(options_.width, options_.height, gl.pack_invert, gl.rgba_rows);
  const std::size_t pixels = static_cast<std::size_t>(options_.width) * options_.height;
  gl.sky_rgb.resize(pixels * 3);
  for (std::size_t i = 0; i < pixels; ++i) std::memcpy(&gl.sky_rgb[3 * i], &gl.rgba_rows[4 * i], 3);
  gl.sky_hpr = camera.hpr;
}

void Renderer::render(const Scene& scene, const Camera& camera, std::vector<std::uint8_t>& rgb) {
  context_.make_current();
  GlResources& gl = *gl_;
  const bool textured = options_.textures;

  glMatrixMode(GL_PROJECTION);
  glLoadMatrixd(column_major(projection_matrix(options_.width, options_.height)).data());

  // Blending needs the real sky behind a translucent shape, so such scenes
  // draw the sky in the frame instead of compositing the cached one.
  const bool translucent_shapes = std::any_of(scene.shapes.begin(), scene.shapes.end(),
                                              [](const Shape& shape) { return shape.color.a < 1.0f; });
  if (!translucent_shapes && gl.sky_hpr != camera.hpr) cache_sky(camera);

  // Alpha 0 marks pixels nothing is drawn on: the cached sky goes there.
  glClearColor(gl.haze_color[0], gl.haze_color[1], gl.haze_color[2], 0.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  if (translucent_shapes) draw_sky(camera);

  const Matrix4 view = view_matrix(camera);
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixd(column_major(view).data());
  // Set under the view matrix, so the light is fixed in the world.
  const GLfloat light_direction[] = {static_cast<GLfloat>(kTowardLight[0]),
                                     static_cast<GLfloat>(kTowardLight[1]),
                                     static_cast<GLfloat>(kTowardLight[2]), 0.0f};
  glLightfv(GL_LIGHT0, GL_POSITION, light_direction);

  // World-space meshes, shared by the shadow and the shape passes.
  gl.shape_meshes.resize(scene.shapes.size());
  for (std::size_t i = 0; i < scene.shapes.size(); ++i) {
    gl.shape_meshes[i].clear();
    add_shape_mesh(gl.shape_meshes[i], scene.shapes[i]);
    transform_to_world(gl.shape_meshes[i], scene.shapes[i].pose);
  }

  // Ground: unlit like drawstuff's, fading into the haze with distance.
  const Vec3 origin = ground_origin(camera);
  build_ground(origin, gl.ground_positions, gl.ground_texcoords, gl.ground_indices);
  glDisable(GL_LIGHTING);
  glDisable(GL_CULL_FACE);
  glEnable(GL_FOG);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  if (textured) {
    glEnable(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, gl.ground_texture);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    draw_indexed(3, gl.ground_positions.data(), nullptr, gl.ground_texcoords.data(),
                 gl.ground_indices);
  } else {
    glDisable(GL_TEXTURE_2D);
    glColor4fv(kFlatGroundColor.data());
    draw_indexed(3, gl.ground_positions.data(), nullptr, nullptr, gl.ground_indices);
  }

  // Shadows: every shape squashed onto z = 0 along the light and drawn as
  // darkened ground. Overlaps stay one shade (opaque, not blended); the
  // polygon offset keeps them in front of the coplanar ground.
  if (options_.shadows) {
    if (textured) {
      glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
      glColor4f(kShadowIntensity, kShadowIntensity, kShadowIntensity, 1.0f);
    } else {
      glColor4f(kFlatGroundColor[0] * kShadowIntensity, kFlatGroundColor[1] * kShadowIntensity,
                kFlatGroundColor[2] * kShadowIntensity, 1.0f);
    }
    glDepthFunc(GL_LEQUAL);
    glDepthMask(GL_FALSE);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(-1.0f, -2.0f);
    for (const Mesh& mesh : gl.shape_meshes) {
      gl.shadow_positions.resize(mesh.positions.size());
      gl.shadow_texcoords.resize(mesh.positions.size() / 3 * 2);
      for (std::size_t v = 0; v < mesh.positions.size() / 3; ++v) {
        const Vec3 on_ground = shadow_on_ground(
            {mesh.positions[3 * v], mesh.positions[3 * v + 1], mesh.positions[3 * v + 2]});
        gl.shadow_positions[3 * v] = static_cast<float>(on_ground[0]);
        gl.shadow_positions[3 * v + 1] = static_cast<float>(on_ground[1]);
        gl.shadow_positions[3 * v + 2] = 0.0f;
        gl.shadow_texcoords[2 * v] = static_cast<float>((on_ground[0] - origin[0]) / kGroundTile);
        gl.shadow_texcoords[2 * v + 1] =
            static_cast<float>((on_ground[1] - origin[1]) / kGroundTile);
      }
      draw_indexed(3, gl.shadow_positions.data(), nullptr,
                   textured ? gl.shadow_texcoords.data() : nullptr, mesh.indices);
    }
    glDisable(GL_POLYGON_OFFSET_FILL);
    glDepthMask(GL_TRUE);
    glDepthFunc(GL_LESS);
  }

  // Shapes: lit, smooth shaded, closed meshes so back faces can be culled.
  glDisable(GL_TEXTURE_2D);
  glEnable(GL_LIGHTING);
  glEnable(GL_CULL_FACE);
  for (std::size_t i = 0; i < scene.shapes.size(); ++i) {
    const Shape& shape = scene.shapes[i];
    const Mesh& mesh = gl.shape_meshes[i];
    const bool translucent = shape.color.a < 1.0f;
    if (translucent) {
      glEnable(GL_BLEND);
      glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    }
    set_material(shape.color);
    draw_indexed(3, mesh.positions.data(), mesh.normals.data(), nullptr, mesh.indices);
    if (translucent) glDisable(GL_BLEND);
  }

  // Read back, top row first, with the cached sky where nothing was drawn.
  read_rgba_top_down(options_.width, options_.height, gl.pack_invert, gl.rgba_rows);
  const std::size_t pixels = static_cast<std::size_t>(options_.width) * options_.height;
  rgb.resize(pixels * 3);
  const std::uint8_t* rgba = gl.rgba_rows.data();
  const std::uint8_t* sky = gl.sky_rgb.data();
  std::uint8_t* out = rgb.data();
  for (std::size_t i = 0; i < pixels; ++i) {
    const std::uint8_t* source = (rgba[4 * i + 3] == 0 && !translucent_shapes) ? sky + 3 * i
                                                                              : rgba + 4 * i;
    out[3 * i] = source[0];
    out[3 * i + 1] = source[1];
    out[3 * i + 2] = source[2];
  }
  if (glGetError() != GL_NO_ERROR) {
    throw EnvironmentError("OpenGL reported an error while rendering a frame");
  }
}

}  // namespace hopsim
