#include "hopsim/render/shape_mesh.hpp"

#include <array>
#include <cmath>
#include <numbers>

namespace hopsim {

void Mesh::clear() {
  positions.clear();
  normals.clear();
  indices.clear();
}

void Mesh::add_vertex(double x, double y, double z, double nx, double ny, double nz) {
  positions.insert(positions.end(),
                   {static_cast<float>(x), static_cast<float>(y), static_cast<float>(z)});
  normals.insert(normals.end(),
                 {static_cast<float>(nx), static_cast<float>(ny), static_cast<float>(nz)});
}

namespace {

void add_box(Mesh& mesh, const Vec3& sides) {
  struct Face {
    int normal_axis;
    double sign;
    int u_axis, v_axis;  // u x v points along the outward normal
  };
  constexpr Face faces[] = {{0, 1, 1, 2}, {0, -1, 2, 1}, {1, 1, 2, 0},
                            {1, -1, 0, 2}, {2, 1, 0, 1}, {2, -1, 1, 0}};
  for (const Face& face : faces) {
    const std::uint32_t first = mesh.vertex_count();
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

// Rings listed from the bottom (-z) to the top; bands between coincident
// rings are zero-area and invisible, which lets caps have their own normals.
void add_revolution(Mesh& mesh, const std::vector<ProfileRing>& profile) {
  static const UnitCircle circle;
  const std::uint32_t first = mesh.vertex_count();
  const std::uint32_t ring_size = kRoundSlices + 1;  // the seam vertex repeats
  for (const ProfileRing& ring : profile) {
    for (int slice = 0; slice <= kRoundSlices; ++slice) {
      const double c = circle.cos_of[slice];
      const double s = circle.sin_of[slice];
      mesh.add_vertex(ring.radius * c, ring.radius * s, ring.z, ring.normal_r * c,
                      ring.normal_r * s, ring.normal_z);
    }
  }
  for (std::uint32_t ring = 0; ring + 1 < profile.size(); ++ring) {
    for (std::uint32_t slice = 0; slice < static_cast<std::uint32_t>(kRoundSlices); ++slice) {
      const std::uint32_t lower = first + ring * ring_size + slice;
      const std::uint32_t upper = lower + ring_size;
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

// ODE's quaternion, body to world, normalised. The norm sums w, x, y, z in
// the order the frames always have: Eigen's normalized() pairs them
// differently, a last-bit difference in the doubles that rounding to float
// almost always hides (the compared frames were identical either way); kept
// so that vertices match earlier frames by construction, not by chance.
Rotation rotation_of_unit(const Quaternion& q) {
  double norm = std::sqrt(q.w() * q.w() + q.x() * q.x() + q.y() * q.y() + q.z() * q.z());
  if (!(norm > 0)) norm = 1;
  return rotation_from_quaternion(Quaternion(q.w() / norm, q.x() / norm, q.y() / norm, q.z() / norm));
}

}  // namespace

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

// Columns scaled and summed (x, then y, then z, then the offset), the order
// of the frames' arithmetic: Eigen's r * v sums a 3x3 product's terms as
// a0 + (a1 + a2), which differs in the last bit for about a fifth of random
// inputs (hidden by rounding to float in the compared frames, but not always).
void transform_to_world(Mesh& mesh, const Pose& pose) {
  const Rotation r = rotation_of_unit(pose.orientation);
  const Vec3& t = pose.position;
  for (std::size_t i = 0; i < mesh.positions.size(); i += 3) {
    const double x = mesh.positions[i], y = mesh.positions[i + 1], z = mesh.positions[i + 2];
    const double nx = mesh.normals[i], ny = mesh.normals[i + 1], nz = mesh.normals[i + 2];
    const Vec3 position = r.col(0) * x + r.col(1) * y + r.col(2) * z + t;
    const Vec3 normal = r.col(0) * nx + r.col(1) * ny + r.col(2) * nz;
    for (int axis = 0; axis < 3; ++axis) {
      mesh.positions[i + axis] = static_cast<float>(position[axis]);
      mesh.normals[i + axis] = static_cast<float>(normal[axis]);
    }
  }
}

}  // namespace hopsim
