#include "hopsim/render/shape_mesh.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace hopsim {
namespace {

Vec3 position(const Mesh& mesh, std::size_t vertex) {
  return {mesh.positions[3 * vertex], mesh.positions[3 * vertex + 1], mesh.positions[3 * vertex + 2]};
}
Vec3 normal(const Mesh& mesh, std::size_t vertex) {
  return {mesh.normals[3 * vertex], mesh.normals[3 * vertex + 1], mesh.normals[3 * vertex + 2]};
}

Mesh mesh_of(ShapeKind kind, const Vec3& size) {
  Mesh mesh;
  add_shape_mesh(mesh, Shape{kind, size, {}, {}});
  return mesh;
}

// Whole triangles, indices in range, normals of unit length, and every
// triangle with area counter-clockwise seen from outside (its geometric
// normal agrees with its vertices' normals).
void expect_well_formed(const Mesh& mesh, const char* what) {
  ASSERT_EQ(mesh.positions.size(), mesh.normals.size()) << what;
  ASSERT_EQ(mesh.indices.size() % 3, 0u) << what;
  for (std::uint32_t index : mesh.indices) ASSERT_LT(index, mesh.vertex_count()) << what;
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v) {
    EXPECT_NEAR(normal(mesh, v).norm(), 1, 1e-6) << what << " vertex " << v;
  }
  int with_area = 0;
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
    const Vec3 a = position(mesh, mesh.indices[t]);
    const Vec3 b = position(mesh, mesh.indices[t + 1]);
    const Vec3 c = position(mesh, mesh.indices[t + 2]);
    const Vec3 face = (b - a).cross(c - a);
    if (face.norm() < 1e-9) continue;  // zero-area bands where caps meet, and at poles
    ++with_area;
    const Vec3 vertex_normals = normal(mesh, mesh.indices[t]) + normal(mesh, mesh.indices[t + 1]) +
                                normal(mesh, mesh.indices[t + 2]);
    EXPECT_GT(face.dot(vertex_normals), 0) << what << " triangle " << t / 3;
  }
  EXPECT_GT(with_area, 0) << what;
}

// Extent along each axis: max minus min of the vertex positions.
Vec3 extent(const Mesh& mesh) {
  Vec3 low = Vec3::Constant(1e9), high = Vec3::Constant(-1e9);
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v) {
    low = low.cwiseMin(position(mesh, v));
    high = high.cwiseMax(position(mesh, v));
  }
  return high - low;
}

constexpr int kRing = kRoundSlices + 1;  // vertices per ring, the seam repeated

TEST(ShapeMesh, BoxHasFourCornersPerFaceAndItsSides) {
  const Mesh box = mesh_of(ShapeKind::Box, {0.8, 0.1, 0.3});
  EXPECT_EQ(box.vertex_count(), 24u);
  EXPECT_EQ(box.indices.size(), 36u);
  expect_well_formed(box, "box");
  EXPECT_TRUE(extent(box).isApprox(Vec3(0.8, 0.1, 0.3), 1e-6));
  // Each face's normal is the axis it faces: the corner lies on that side.
  for (std::size_t v = 0; v < box.vertex_count(); ++v) {
    const Vec3 n = normal(box, v);
    int axis = 0;
    n.cwiseAbs().maxCoeff(&axis);
    EXPECT_EQ(n.cwiseAbs().sum(), 1.0f);
    EXPECT_GT(position(box, v)[axis] * n[axis], 0);
  }
}

TEST(ShapeMesh, CapsuleIsItsLengthPlusTwoRadiiLong) {
  const double radius = 0.03, length = 0.45;
  const Mesh capsule = mesh_of(ShapeKind::Capsule, {radius, length, 0});
  EXPECT_EQ(capsule.vertex_count(), static_cast<std::uint32_t>(2 * (kHemisphereStacks + 1) * kRing));
  expect_well_formed(capsule, "capsule");
  EXPECT_NEAR(extent(capsule).z(), length + 2 * radius, 1e-6);
  EXPECT_NEAR(extent(capsule).x(), 2 * radius, 1e-6);
  // Every vertex is one radius from the axis segment, along its normal.
  for (std::size_t v = 0; v < capsule.vertex_count(); ++v) {
    const Vec3 p = position(capsule, v);
    const Vec3 on_axis(0, 0, std::clamp(p.z(), -length / 2, length / 2));
    EXPECT_NEAR((p - on_axis).norm(), radius, 1e-6) << v;
    EXPECT_TRUE(((p - on_axis) / radius).isApprox(normal(capsule, v), 1e-4)) << v;
  }
}

TEST(ShapeMesh, SphereVerticesLieOnItsSurfaceWithRadialNormals) {
  const double radius = 0.025;
  const Mesh sphere = mesh_of(ShapeKind::Sphere, {radius, 0, 0});
  EXPECT_EQ(sphere.vertex_count(), static_cast<std::uint32_t>((kSphereStacks + 1) * kRing));
  expect_well_formed(sphere, "sphere");
  for (std::size_t v = 0; v < sphere.vertex_count(); ++v) {
    EXPECT_NEAR(position(sphere, v).norm(), radius, 1e-7) << v;
    EXPECT_TRUE((position(sphere, v) / radius).isApprox(normal(sphere, v), 1e-4)) << v;
  }
  EXPECT_TRUE(extent(sphere).isApprox(Vec3::Constant(2 * radius), 1e-6));
}

TEST(ShapeMesh, CylinderHasFlatCapsAndItsLength) {
  const double radius = 0.05, length = 0.3;
  const Mesh cylinder = mesh_of(ShapeKind::Cylinder, {radius, length, 0});
  EXPECT_EQ(cylinder.vertex_count(), static_cast<std::uint32_t>(6 * kRing));
  expect_well_formed(cylinder, "cylinder");
  EXPECT_NEAR(extent(cylinder).z(), length, 1e-7);
  EXPECT_NEAR(extent(cylinder).y(), 2 * radius, 1e-6);
  for (std::size_t v = 0; v < cylinder.vertex_count(); ++v) {
    const Vec3 n = normal(cylinder, v);
    if (n.z() != 0) {  // a cap
      EXPECT_NEAR(std::abs(position(cylinder, v).z()), length / 2, 1e-7);
    }
  }
}

TEST(ShapeMesh, ShapesAppendedToOneMeshKeepTheirOwnIndices) {
  Mesh mesh;
  add_shape_mesh(mesh, Shape{ShapeKind::Box, {1, 1, 1}, {}, {}});
  const std::uint32_t box_vertices = mesh.vertex_count();
  add_shape_mesh(mesh, Shape{ShapeKind::Sphere, {0.5, 0, 0}, {}, {}});
  expect_well_formed(mesh, "box and sphere");
  const auto sphere_indices = std::vector<std::uint32_t>(mesh.indices.begin() + 36, mesh.indices.end());
  EXPECT_EQ(*std::min_element(sphere_indices.begin(), sphere_indices.end()), box_vertices);
  mesh.clear();
  EXPECT_EQ(mesh.vertex_count(), 0u);
  EXPECT_TRUE(mesh.indices.empty());
}

TEST(ShapeMesh, TransformToWorldTurnsAndMovesPositionsAndTurnsNormals) {
  const double half_turn = std::numbers::pi / 4;  // a quarter turn about z
  const Pose pose{Vec3(1, 2, 3), Quaternion(std::cos(half_turn), 0, 0, std::sin(half_turn))};
  const Mesh body = mesh_of(ShapeKind::Box, {0.8, 0.1, 0.3});
  Mesh world = body;
  transform_to_world(world, pose);
  expect_well_formed(world, "turned box");
  for (std::size_t v = 0; v < body.vertex_count(); ++v) {
    const Vec3 p = position(body, v);
    const Vec3 n = normal(body, v);
    EXPECT_TRUE(position(world, v).isApprox(Vec3(1 - p.y(), 2 + p.x(), 3 + p.z()), 1e-6)) << v;
    EXPECT_TRUE(normal(world, v).isApprox(Vec3(-n.y(), n.x(), n.z()), 1e-6)) << v;
  }
}

TEST(ShapeMesh, TransformToWorldNormalisesADriftedQuaternion) {
  const Quaternion unit(Eigen::AngleAxisd(0.7, Vec3(0.3, -0.8, 0.5).normalized()));
  const Quaternion drifted(unit.coeffs() * 1.01);
  const Mesh body = mesh_of(ShapeKind::Capsule, {0.03, 0.4, 0});
  Mesh from_unit = body, from_drifted = body;
  transform_to_world(from_unit, {Vec3(0, 0, 1), unit});
  transform_to_world(from_drifted, {Vec3(0, 0, 1), drifted});
  for (std::size_t i = 0; i < body.positions.size(); ++i) {
    EXPECT_NEAR(from_drifted.positions[i], from_unit.positions[i], 1e-6);
    EXPECT_NEAR(from_drifted.normals[i], from_unit.normals[i], 1e-6);
  }
}

}  // namespace
}  // namespace hopsim
