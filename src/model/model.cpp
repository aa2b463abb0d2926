#include "hopsim/model/model.hpp"

#include <ode/ode.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "hopsim/model/ode_runtime.hpp"

namespace hopsim {

namespace {

Pose pose_of(dBodyID body) {
  const dReal* p = dBodyGetPosition(body);
  const dReal* q = dBodyGetQuaternion(body);
  return {Vec3(p[0], p[1], p[2]), quaternion_from_wxyz(q)};
}

// Capsule mass with its axis along z, as the shapes lie (the reference
// computed it along x; harmless in 2D, wrong in 3D).
dBodyID make_capsule_body(dWorldID world, double mass, double radius, double length, Vec3 centre) {
  dBodyID body = dBodyCreate(world);
  dMass m;
  dMassSetCapsuleTotal(&m, mass, 3, radius, length);
  dBodySetMass(body, &m);
  dBodySetPosition(body, centre[0], centre[1], centre[2]);
  return body;
}

// ODE's heightfield lies in its local x-z plane with y up and its samples
// centred on the geom. Turned +90 deg about x, local y becomes world z and
// local z becomes world -y: so ODE's row z is the grid's row ny - 1 - z. ODE
// asks for each height it needs, read from the shared grid in place: no run
// copies it.
dReal heightfield_height(void* grid_data, int x, int z) {
  const HeightGrid& grid = *static_cast<const HeightGrid*>(grid_data);
  return grid.at(x, grid.ny - 1 - z);
}

dGeomID make_heightfield(dSpaceID space, dHeightfieldDataID data, const HeightGrid& grid) {
  const double width = grid.x_end() - grid.x0, depth = grid.y_end() - grid.y0;
  const auto [low, high] = std::minmax_element(grid.z.begin(), grid.z.end());
  // Thickness 1 m below the lowest sample.
  dGeomHeightfieldDataBuildCallback(data, const_cast<HeightGrid*>(&grid), &heightfield_height, width, depth, grid.nx,
                                    grid.ny, 1.0, 0.0, 1.0, 0);
  dGeomHeightfieldDataSetBounds(data, *low, *high);
  dGeomID geom = dCreateHeightfield(space, data, 1);
  dMatrix3 turn;
  dRFromAxisAndAngle(turn, 1, 0, 0, std::numbers::pi / 2);
  dGeomSetRotation(geom, turn);
  dGeomSetPosition(geom, grid.x0 + width / 2, grid.y0 + depth / 2, 0);
  return geom;
}

// A planar robot's ground varies along x only, yet the heightfield's
// triangles put its contacts a rounding off the robot's plane, and nothing
// else holds a planar robot upright in roll: each contact is moved onto the
// part's plane and its normal into it, as the plane z = 0 has them.
void keep_in_plane(dContactGeom& contact, dGeomID part) {
  contact.pos[1] = dGeomGetPosition(part)[1];
  const double length = std::hypot(contact.normal[0], contact.normal[2]);
  if (length > 0) {
    contact.normal[0] /= length;
    contact.normal[2] /= length;
  }
  contact.normal[1] = 0;
}

}  // namespace

struct HopperModel::Ode {
  struct Leg {
    dBodyID leg = nullptr, slider = nullptr;
    dGeomID leg_geom = nullptr, slider_geom = nullptr;
    dJointID hip = nullptr, prismatic = nullptr;
    double lower_stop = 0;
  };

  explicit Ode(const RobotSpec& spec) : spec(spec) {}
  ~Ode() {
    if (heightfield) dGeomHeightfieldDataDestroy(heightfield);
    if (contacts) dJointGroupDestroy(contacts);
    if (space) dSpaceDestroy(space);  // destroys its geoms
    if (world) dWorldDestroy(world);  // destroys bodies and joints
  }
  Ode(const Ode&) = delete;
  Ode& operator=(const Ode&) = delete;

  static void near_callback(void* self, dGeomID a, dGeomID b);
  void handle_pair(dGeomID a, dGeomID b);

  const RobotSpec& spec;
  dWorldID world = nullptr;
  dSpaceID space = nullptr;
  dJointGroupID contacts = nullptr;
  bool contacts_pending = false;  // collide() made contacts no step() has consumed yet
  dGeomID ground = nullptr;
  dHeightfieldDataID heightfield = nullptr;  // the terrain's grid, when there is one (ODE reads it in place)
  const Terrain* terrain = nullptr;
  dBodyID body = nullptr;
  dGeomID body_geom = nullptr;
  std::vector<Leg> legs;
  std::array<bool, kMaxLegs> foot_contact{};
  bool body_contact = false;
  std::vector<dContactGeom> contact_buffer;
  std::string collide_error;  // an OdeError met inside dSpaceCollide, thrown once it returns
};

// What ODE refuses while the robot is built (an OdeError) leaves nothing
// behind: ode_ holds each object as it is made, and its destructor frees them.
HopperModel::HopperModel(const RobotSpec& spec, const InitialConditions& initial, const Terrain* terrain)
    : bodies_(model_bodies(spec.leg_count())), ode_(std::make_unique<Ode>(spec)) {
  ensure_ode_initialised();
  Ode& o = *ode_;
  o.world = dWorldCreate();
  dWorldSetGravity(o.world, 0, 0, spec.world.gravity);
  dWorldSetERP(o.world, spec.world.erp);
  dWorldSetCFM(o.world, spec.world.cfm);
  dWorldSetContactSurfaceLayer(o.world, spec.contact.surface_layer);
  o.space = dSimpleSpaceCreate(nullptr);
  o.contacts = dJointGroupCreate(0);
  o.terrain = terrain;
  if (terrain) {
    o.heightfield = dGeomHeightfieldDataCreate();
    o.ground = make_heightfield(o.space, o.heightfield, *terrain->grid());
  } else {
    o.ground = dCreatePlane(o.space, 0, 0, 1, 0);
  }
  o.contact_buffer.resize(spec.contact.max_points);

  Vec3 origin = {spec.body.position[0] + initial.position_offset[0],
                 spec.body.position[1] + initial.position_offset[1],
                 spec.body.position[2] + initial.position_offset[2]};
  // On uneven ground the robot starts as high above its highest foot's ground as above the plane.
  if (terrain) {
    double ground = terrain->surface(origin[0], origin[1]);
    for (const Vec2& hip : spec.hips)
      ground = std::max(ground, terrain->surface(origin[0] + hip[0], origin[1] + hip[1]));
    origin[2] += ground;
  }
  o.body = dBodyCreate(o.world);
  dMass body_mass;
  dMassSetBoxTotal(&body_mass, spec.body.mass, spec.body.size[0], spec.body.size[1], spec.body.size[2]);
  dBodySetMass(o.body, &body_mass);
  dBodySetPosition(o.body, origin[0], origin[1], origin[2]);
  dBodySetAngularVel(o.body, initial.body_angular_velocity[0], initial.body_angular_velocity[1],
                     initial.body_angular_velocity[2]);
  o.body_geom = dCreateBox(o.space, spec.body.size[0], spec.body.size[1], spec.body.size[2]);
  dGeomSetBody(o.body_geom, o.body);

  const double limit = spec.leg.angle_limit_deg * std::numbers::pi / 180;
  for (const Vec2& hip_offset : spec.hips) {
    Ode::Leg leg;
    const Vec3 hip = {origin[0] + hip_offset[0], origin[1] + hip_offset[1], origin[2]};
    leg.leg = make_capsule_body(o.world, spec.leg.mass, spec.leg.radius, spec.leg.length,
                                {hip[0], hip[1], hip[2] - spec.leg.length / 2});
    leg.slider = make_capsule_body(o.world, spec.slider.mass, spec.slider.radius, spec.slider.length,
                                   {hip[0], hip[1], hip[2] - spec.slider.offset});
    leg.leg_geom = dCreateCapsule(o.space, spec.leg.radius, spec.leg.length);
    dGeomSetBody(leg.leg_geom, leg.leg);
    leg.slider_geom = dCreateCapsule(o.space, spec.slider.radius, spec.slider.length);
    dGeomSetBody(leg.slider_geom, leg.slider);

    // Hips attach (leg, body); the reverse falls at once (SPEC section 2).
    if (spec.dim == 2) {
      leg.hip = dJointCreateHinge(o.world, nullptr);
      dJointAttach(leg.hip, leg.leg, o.body);
      dJointSetHingeAnchor(leg.hip, hip[0], hip[1], hip[2]);
      dJointSetHingeAxis(leg.hip, 0, 1, 0);
      dJointSetHingeParam(leg.hip, dParamLoStop, -limit);
      dJointSetHingeParam(leg.hip, dParamHiStop, limit);
    } else {
      leg.hip = dJointCreateUniversal(o.world, nullptr);
      dJointAttach(leg.hip, leg.leg, o.body);
      dJointSetUniversalAnchor(leg.hip, hip[0], hip[1], hip[2]);
      // ODE's defaults are axis 1 = x, axis 2 = y, and each set recomputes
      // the cross from both axes: a step through z keeps them apart, so
      // dRFrom2Axes never meets parallel axes (the reference's warning).
      dJointSetUniversalAxis1(leg.hip, 0, 0, 1);
      dJointSetUniversalAxis2(leg.hip, 1, 0, 0);
      dJointSetUniversalAxis1(leg.hip, 0, 1, 0);
      // Both axes get stops (the reference limited the first only).
      dJointSetUniversalParam(leg.hip, dParamLoStop, -limit);
      dJointSetUniversalParam(leg.hip, dParamHiStop, limit);
      dJointSetUniversalParam(leg.hip, dParamLoStop2, -limit);
      dJointSetUniversalParam(leg.hip, dParamHiStop2, limit);
    }
    // Sliders attach (leg, slider) along +z: positive force lengthens the leg.
    leg.prismatic = dJointCreateSlider(o.world, nullptr);
    dJointAttach(leg.prismatic, leg.leg, leg.slider);
    dJointSetSliderAxis(leg.prismatic, 0, 0, 1);
    dJointSetSliderParam(leg.prismatic, dParamHiStop, spec.slider.upper_stop);
    dJointSetSliderParam(leg.prismatic, dParamLoStop, spec.slider.lower_stop);
    leg.lower_stop = spec.slider.lower_stop;
    o.legs.push_back(leg);
  }
}

HopperModel::~HopperModel() = default;

void HopperModel::Ode::near_callback(void* self, dGeomID a, dGeomID b) {
  auto* ode = static_cast<Ode*>(self);
  // No exception may unwind through dSpaceCollide (the space would stay
  // locked, and destroying it would fail): collide() throws it afterwards.
  try {
    ode->handle_pair(a, b);
  } catch (const OdeError& e) {
    if (ode->collide_error.empty()) ode->collide_error = e.what();
  }
}

void HopperModel::Ode::handle_pair(dGeomID a, dGeomID b) {
  // Robot parts never collide with each other: only with the ground.
  if (a != ground && b != ground) return;
  dGeomID part = a == ground ? b : a;
  int n = dCollide(part, ground, static_cast<int>(contact_buffer.size()), contact_buffer.data(), sizeof(dContactGeom));
  if (n <= 0) return;
  if (part == body_geom) body_contact = true;
  for (size_t i = 0; i < legs.size(); ++i)
    if (part == legs[i].slider_geom) foot_contact[i] = true;

  dBodyID part_body = dGeomGetBody(part);
  for (int i = 0; i < n; ++i) {
    dContact contact{};
    contact.surface.mode = dContactBounce;
    contact.surface.mu = std::isinf(spec.contact.friction) ? dInfinity : spec.contact.friction;
    contact.surface.bounce = spec.contact.bounce;
    contact.surface.bounce_vel = 0;
    if (spec.contact.soft_cfm > 0) {
      contact.surface.mode |= dContactSoftCFM;
      contact.surface.soft_cfm = spec.contact.soft_cfm;
    }
    contact.geom = contact_buffer[i];
    if (terrain && spec.dim == 2) keep_in_plane(contact.geom, part);
    dJointID joint = dJointCreateContact(world, contacts, &contact);
    dJointAttach(joint, part_body, nullptr);
  }
}

void HopperModel::collide() {
  Ode& o = *ode_;
  if (o.contacts_pending) dJointGroupEmpty(o.contacts);  // a fall ended the last step before it integrated
  o.foot_contact.fill(false);
  o.body_contact = false;
  dSpaceCollide(o.space, &o, &Ode::near_callback);
  o.contacts_pending = true;
  if (!o.collide_error.empty()) throw OdeError(o.collide_error);
}

Sensors HopperModel::read_sensors(double time) const {
  const Ode& o = *ode_;
  Sensors s;
  s.time = time;
  const dReal* p = dBodyGetPosition(o.body);
  s.body_position = {p[0], p[1], p[2]};
  s.body_rotation = rotation_from_ode(dBodyGetRotation(o.body));
  s.body_contact = o.body_contact;
  if (o.terrain) s.ground_height = o.terrain->surface(p[0], p[1]);
  s.leg_count = static_cast<int>(o.legs.size());
  for (size_t i = 0; i < o.legs.size(); ++i) {
    const Ode::Leg& leg = o.legs[i];
    LegSensors& out = s.legs[i];
    if (o.spec.dim == 2) {
      out.hip_angle = {dJointGetHingeAngle(leg.hip), 0.0};
    } else {
      out.hip_angle = {dJointGetUniversalAngle1(leg.hip), dJointGetUniversalAngle2(leg.hip)};
    }
    out.slider_position = dJointGetSliderPosition(leg.prismatic);
    out.foot_contact = o.foot_contact[i];
  }
  return s;
}

void HopperModel::apply(const Command& command) {
  Ode& o = *ode_;
  for (size_t i = 0; i < o.legs.size(); ++i) {
    Ode::Leg& leg = o.legs[i];
    const LegCommand& c = command.legs[i];
    if (o.spec.dim == 2)
      dJointAddHingeTorque(leg.hip, c.hip_torque[kAxisY]);
    else
      dJointAddUniversalTorques(leg.hip, c.hip_torque[kAxisY], c.hip_torque[kAxisX]);
    dJointAddSliderForce(leg.prismatic, c.slider_force);
    if (c.slider_lower_stop != leg.lower_stop) {
      dJointSetSliderParam(leg.prismatic, dParamLoStop, c.slider_lower_stop);
      leg.lower_stop = c.slider_lower_stop;
    }
  }
}

void HopperModel::step() {
  Ode& o = *ode_;
  dWorldStep(o.world, o.spec.sim.step);
  dJointGroupEmpty(o.contacts);
  o.contacts_pending = false;
}

BodyPoses HopperModel::poses() const {
  // The order model_bodies() names: the body, then each leg and its slider.
  const Ode& o = *ode_;
  BodyPoses out;
  out.poses[out.count++] = pose_of(o.body);
  for (const Ode::Leg& leg : o.legs) {
    out.poses[out.count++] = pose_of(leg.leg);
    out.poses[out.count++] = pose_of(leg.slider);
  }
  return out;
}

void HopperModel::apply_body_force(const Vec3& force) { dBodyAddForce(ode_->body, force.x(), force.y(), force.z()); }

Vec3 HopperModel::body_linear_velocity() const {
  const dReal* v = dBodyGetLinearVel(ode_->body);
  return {v[0], v[1], v[2]};
}

}  // namespace hopsim
