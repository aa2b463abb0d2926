#include "hopsim/render/renderer.hpp"

#include <GL/osmesa.h>

#include <algorithm>
#include <array>
#include <cstring>

#include "hopsim/core/errors.hpp"
#include "hopsim/render/png_image.hpp"
#include "hopsim/render/shape_mesh.hpp"
#include "hopsim/render/sky_and_ground.hpp"
#include "hopsim/render/terrain_mesh.hpp"
#include "hopsim/render/textures.hpp"

namespace hopsim {

namespace {

// m: the flat plane reaches this far under the terrain's ends, so no crack
// opens between their edges (their vertices along the seam differ).
constexpr double kGroundUnderTerrain = 0.01;

static_assert(sizeof(GLuint) == sizeof(std::uint32_t), "meshes hold GL's index type");

// Eigen is column-major, as glLoadMatrixd expects.
void load_matrix(GLenum mode, const Matrix4& m) {
  glMatrixMode(mode);
  glLoadMatrixd(m.data());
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
                  const float* texcoords, const std::vector<std::uint32_t>& indices,
                  const float* colors = nullptr) {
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
  if (colors != nullptr) {
    glEnableClientState(GL_COLOR_ARRAY);
    glColorPointer(4, GL_FLOAT, 0, colors);
  } else {
    glDisableClientState(GL_COLOR_ARRAY);
  }
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(indices.size()), GL_UNSIGNED_INT,
                 indices.data());
}

// The terrain's mesh for the last camera position, rebuilt only when the
// grid or the camera's ground origin (whole tiles) changes: a frame depends
// on its scene and camera alone, never on earlier frames.
struct TerrainCache {
  std::shared_ptr<const HeightGrid> grid;  // held, so its address cannot come back as another grid's
  GridBends bends;                         // of grid
  std::optional<Vec3> origin;              // the mesh was built for; none: not built
  TerrainMesh mesh;
  std::vector<float> colors;  // rgba per mesh vertex: its shade, halved when textured (doubled back by GL_RGB_SCALE)

  const TerrainMesh& update(const std::shared_ptr<const HeightGrid>& scene_grid, const Vec3& ground_origin,
                            bool textured) {
    if (grid != scene_grid) {
      bends = grid_bends(*scene_grid);
      grid = scene_grid;
      origin.reset();
    }
    if (origin != ground_origin) {
      build_terrain_mesh(*grid, bends, ground_origin, mesh);
      origin = ground_origin;
      colors.resize(mesh.shades.size() * 4);
      for (std::size_t v = 0; v < mesh.shades.size(); ++v) {
        const float shade = mesh.shades[v];
        for (int channel = 0; channel < 3; ++channel) {
          colors[4 * v + channel] = textured ? shade / 2 : kFlatGroundColor[channel] * shade;
        }
        colors[4 * v + 3] = 1.0f;
      }
    }
    return mesh;
  }
};

// Draws the terrain's mesh lit by its vertices' shades: the ground texture
// times twice the colour (so level ground, colour 0.5, matches the flat
// plane's texture exactly), or the flat ground colour already shaded.
void draw_terrain(const TerrainCache& terrain, bool textured) {
  const TerrainMesh& mesh = terrain.mesh;
  if (textured) {
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_MODULATE);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_TEXTURE);
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_RGB, GL_SRC_COLOR);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_PRIMARY_COLOR);
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND1_RGB, GL_SRC_COLOR);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_REPLACE);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_ALPHA, GL_PRIMARY_COLOR);
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_ALPHA, GL_SRC_ALPHA);
    glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 2.0f);
    draw_indexed(3, mesh.positions.data(), nullptr, mesh.texcoords.data(), mesh.indices,
                 terrain.colors.data());
    glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 1.0f);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  } else {
    draw_indexed(3, mesh.positions.data(), nullptr, nullptr, mesh.indices, terrain.colors.data());
  }
  glDisableClientState(GL_COLOR_ARRAY);
}

// Shadows onto the terrain as drawn (and the flat plane beside it), all
// shapes in one batch of separate triangles; colour and state as set up.
void draw_shadows_on_terrain(const std::vector<Mesh>& shapes, const TerrainMesh& terrain, bool textured,
                             std::vector<float>& positions, std::vector<float>& texcoords) {
  positions.clear();
  for (const Mesh& mesh : shapes) add_shadow_on_terrain(mesh, terrain, positions);
  const std::size_t vertices = positions.size() / 3;
  texcoords.resize(vertices * 2);
  for (std::size_t v = 0; v < vertices; ++v) {
    const std::array<float, 2> texcoord =
        ground_texcoord({positions[3 * v], positions[3 * v + 1], 0.0}, terrain.origin);
    texcoords[2 * v] = texcoord[0];
    texcoords[2 * v + 1] = texcoord[1];
  }
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, positions.data());
  glDisableClientState(GL_NORMAL_ARRAY);
  glDisableClientState(GL_COLOR_ARRAY);
  if (textured) {
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glTexCoordPointer(2, GL_FLOAT, 0, texcoords.data());
  } else {
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
  }
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(vertices));
}

}  // namespace

struct Renderer::GlResources {
  GlTexture ground_texture;                          // none when textures are off
  GlTexture sky_texture;                             // none when textures are off
  std::array<float, 4> haze_color = kPlainSkyColor;  // sky at the horizon, ground fades to it
  bool pack_invert = false;                          // GL_MESA_pack_invert: read rows top first

  TexturedMesh sky;  // the dome around the eye, built once

  // Rebuilt every frame; kept to reuse their memory.
  TexturedMesh ground;                  // world coordinates, world-fixed texture
  std::vector<Mesh> shape_meshes;       // one per scene shape, world coordinates
  std::vector<float> shadow_positions;  // xyz on z = 0 (or on the terrain)
  std::vector<float> shadow_texcoords;  // st, same mapping as the ground
  TerrainCache terrain;                 // used when a scene has a ground grid
  std::vector<std::uint8_t> rgba_rows;  // readback, top row first once flipped

  // The sky depends only on the camera's orientation (the dome moves with
  // the eye), so it is drawn once per orientation and composited into
  // frames wherever nothing else was drawn. Saves a third of a frame.
  std::vector<std::uint8_t> sky_rgb;  // width x height x 3, rows top to bottom
  std::optional<Vec3> sky_hpr;        // deg, orientation sky_rgb was drawn for
};

Renderer::Renderer(const RenderOptions& options)
    : options_(options),
      context_(options.width, options.height),
      gl_(std::make_unique<GlResources>()) {
  if (options_.textures_dir.empty()) options_.textures_dir = default_textures_dir();
  context_.make_current();

  if (options_.textures) {
    const RgbImage ground = load_texture_image(options_.textures_dir, "ground.png");
    const RgbImage sky = load_texture_image(options_.textures_dir, "sky.png");
    gl_->ground_texture = GlTexture(ground, TextureWrap::Repeat, TextureWrap::Repeat);
    gl_->sky_texture = GlTexture(sky, TextureWrap::Repeat, TextureWrap::ClampToEdge);
    gl_->haze_color = horizon_color(sky);
  }
  build_sky_dome(gl_->sky);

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
  load_matrix(GL_MODELVIEW, view_matrix(at_origin));
  glDisable(GL_LIGHTING);
  glDisable(GL_FOG);
  glDisable(GL_CULL_FACE);
  glDisable(GL_DEPTH_TEST);
  glDepthMask(GL_FALSE);
  if (options_.textures) {
    glEnable(GL_TEXTURE_2D);
    gl.sky_texture.bind();
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    draw_indexed(3, gl.sky.positions.data(), nullptr, gl.sky.texcoords.data(), gl.sky.indices);
  } else {
    glDisable(GL_TEXTURE_2D);
    glColor4fv(kPlainSkyColor.data());
    draw_indexed(3, gl.sky.positions.data(), nullptr, nullptr, gl.sky.indices);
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

  load_matrix(GL_PROJECTION, projection_matrix(options_.width, options_.height));

  // Blending needs the real sky behind a translucent shape, so such scenes
  // draw the sky in the frame instead of compositing the cached one.
  const bool translucent_shapes = std::any_of(scene.shapes.begin(), scene.shapes.end(),
                                              [](const Shape& shape) { return shape.color.a < 1.0f; });
  if (!translucent_shapes && gl.sky_hpr != camera.hpr) cache_sky(camera);

  // Alpha 0 marks pixels nothing is drawn on: the cached sky goes there.
  glClearColor(gl.haze_color[0], gl.haze_color[1], gl.haze_color[2], 0.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  if (translucent_shapes) draw_sky(camera);

  load_matrix(GL_MODELVIEW, view_matrix(camera));
  // Set under the view matrix, so the light is fixed in the world.
  const Vec3 light = toward_light();
  const GLfloat light_direction[] = {static_cast<GLfloat>(light[0]), static_cast<GLfloat>(light[1]),
                                     static_cast<GLfloat>(light[2]), 0.0f};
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
  const TerrainMesh* terrain =
      scene.ground ? &gl.terrain.update(scene.ground, origin, textured) : nullptr;
  if (terrain != nullptr && !terrain->empty()) {
    build_ground_beside(origin, terrain->xs.front() + kGroundUnderTerrain,
                        terrain->xs.back() - kGroundUnderTerrain, gl.ground);
  } else {
    build_ground(origin, gl.ground);
  }
  glDisable(GL_LIGHTING);
  glDisable(GL_CULL_FACE);
  glEnable(GL_FOG);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  if (textured) {
    glEnable(GL_TEXTURE_2D);
    gl.ground_texture.bind();
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    draw_indexed(3, gl.ground.positions.data(), nullptr, gl.ground.texcoords.data(),
                 gl.ground.indices);
  } else {
    glDisable(GL_TEXTURE_2D);
    glColor4fv(kFlatGroundColor.data());
    draw_indexed(3, gl.ground.positions.data(), nullptr, nullptr, gl.ground.indices);
  }
  // The terrain: the same texture, shaded by each vertex's tilt to the light.
  if (terrain != nullptr && !terrain->empty()) draw_terrain(gl.terrain, textured);

  // Shadows: every shape squashed onto z = 0 (or onto the terrain) along the
  // light and drawn as darkened ground. Overlaps stay one shade (opaque, not
  // blended); the polygon offset keeps them in front of the coplanar ground.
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
    if (terrain != nullptr) {
      draw_shadows_on_terrain(gl.shape_meshes, *terrain, textured, gl.shadow_positions,
                              gl.shadow_texcoords);
    } else {
      for (const Mesh& mesh : gl.shape_meshes) {
        gl.shadow_positions.resize(mesh.positions.size());
        gl.shadow_texcoords.resize(mesh.positions.size() / 3 * 2);
        for (std::size_t v = 0; v < mesh.positions.size() / 3; ++v) {
          const Vec3 on_ground = shadow_on_ground(
              {mesh.positions[3 * v], mesh.positions[3 * v + 1], mesh.positions[3 * v + 2]});
          gl.shadow_positions[3 * v] = static_cast<float>(on_ground[0]);
          gl.shadow_positions[3 * v + 1] = static_cast<float>(on_ground[1]);
          gl.shadow_positions[3 * v + 2] = 0.0f;
          const std::array<float, 2> texcoord = ground_texcoord(on_ground, origin);
          gl.shadow_texcoords[2 * v] = texcoord[0];
          gl.shadow_texcoords[2 * v + 1] = texcoord[1];
        }
        draw_indexed(3, gl.shadow_positions.data(), nullptr,
                     textured ? gl.shadow_texcoords.data() : nullptr, mesh.indices);
      }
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
