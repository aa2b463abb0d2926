// Triangle meshes of the scene's shapes (box, capsule, cylinder, sphere), in
// body coordinates and then moved to the world. Pure: no GL; the GL passes
// draw these arrays as they are.
#pragma once

#include <cstdint>
#include <vector>

#include "hopsim/core/geometry.hpp"
#include "hopsim/render/scene.hpp"

namespace hopsim {

inline constexpr int kRoundSlices = 32;       // segments around capsules, cylinders and spheres
inline constexpr int kHemisphereStacks = 8;   // rings from a cap's equator to its pole
inline constexpr int kSphereStacks = 16;      // rings from pole to pole

// Indexed triangles, counter-clockwise seen from outside. Floats, as GL draws them.
struct Mesh {
  std::vector<float> positions;        // xyz per vertex, m
  std::vector<float> normals;          // xyz per vertex, unit
  std::vector<std::uint32_t> indices;  // three per triangle

  void clear();
  std::uint32_t vertex_count() const { return static_cast<std::uint32_t>(positions.size() / 3); }
  void add_vertex(double x, double y, double z, double nx, double ny, double nz);
};

// Appends the shape's surface in body coordinates: a box centred on the
// origin; capsules and cylinders along local z, centred; a sphere at the origin.
void add_shape_mesh(Mesh& mesh, const Shape& shape);

// Moves a mesh from body to world coordinates (positions and normals). The
// quaternion is normalised first, so slightly drifted poses from a log still
// give a rotation.
void transform_to_world(Mesh& mesh, const Pose& pose);

}  // namespace hopsim
