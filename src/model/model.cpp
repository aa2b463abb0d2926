#include "hopsim/model/model.hpp"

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

}  // namespace

HopperModel::HopperModel(const RobotSpec& spec, const InitialConditions& initial) : spec_(spec) {
  ensure_ode_initialised();
  // What ODE refuses while the robot is built leaves nothing behind.
  try {
    build(initial);
  } catch (...) {
    destroy();
    throw;
  }
}

void HopperModel::build(const InitialConditions& initial) {
  const RobotSpec& spec = spec_;
  world_ = dWorldCreate();
  dWorldSetGravity(world_, 0, 0, spec.world.gravity);
  dWorldSetERP(world_, spec.world.erp);
  dWorldSetCFM(world_, spec.world.cfm);
  dWorldSetContactSurfaceLayer(world_, spec.contact.surface_layer);
  space_ = dSimpleSpaceCreate(nullptr);
  contacts_ = dJointGroupCreate(0);
  ground_ = dCreatePlane(space_, 0, 0, 1, 0);
  contact_buffer_.resize(spec.contact.max_points);

  const Vec3 origin = {spec.body.position[0] + initial.position_offset[0],
                       spec.body.position[1] + initial.position_offset[1],
                       spec.body.position[2] + initial.position_offset[2]};
  body_ = dBodyCreate(world_);
  dMass body_mass;
  dMassSetBoxTotal(&body_mass, spec.body.mass, spec.body.size[0], spec.body.size[1], spec.body.size[2]);
  dBodySetMass(body_, &body_mass);
  dBodySetPosition(body_, origin[0], origin[1], origin[2]);
  dBodySetAngularVel(body_, initial.body_angular_velocity[0], initial.body_angular_velocity[1],
                     initial.body_angular_velocity[2]);
  body_geom_ = dCreateBox(space_, spec.body.size[0], spec.body.size[1], spec.body.size[2]);
  dGeomSetBody(body_geom_, body_);

  const double limit = spec.leg.angle_limit_deg * std::numbers::pi / 180;
  for (const Vec2& hip_offset : spec.hips) {
    Leg leg;
    const Vec3 hip = {origin[0] + hip_offset[0], origin[1] + hip_offset[1], origin[2]};
    leg.leg = make_capsule_body(world_, spec.leg.mass, spec.leg.radius, spec.leg.length,
                                {hip[0], hip[1], hip[2] - spec.leg.length / 2});
    leg.slider = make_capsule_body(world_, spec.slider.mass, spec.slider.radius, spec.slider.length,
                                   {hip[0], hip[1], hip[2] - spec.slider.offset});
    leg.leg_geom = dCreateCapsule(space_, spec.leg.radius, spec.leg.length);
    dGeomSetBody(leg.leg_geom, leg.leg);
    leg.slider_geom = dCreateCapsule(space_, spec.slider.radius, spec.slider.length);
    dGeomSetBody(leg.slider_geom, leg.slider);

    // Hips attach (leg, body); the reverse falls at once (SPEC section 2).
    if (spec.dim == 2) {
      leg.hip = dJointCreateHinge(world_, nullptr);
      dJointAttach(leg.hip, leg.leg, body_);
      dJointSetHingeAnchor(leg.hip, hip[0], hip[1], hip[2]);
      dJointSetHingeAxis(leg.hip, 0, 1, 0);
      dJointSetHingeParam(leg.hip, dParamLoStop, -limit);
      dJointSetHingeParam(leg.hip, dParamHiStop, limit);
    } else {
      leg.hip = dJointCreateUniversal(world_, nullptr);
      dJointAttach(leg.hip, leg.leg, body_);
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
    leg.prismatic = dJointCreateSlider(world_, nullptr);
    dJointAttach(leg.prismatic, leg.leg, leg.slider);
    dJointSetSliderAxis(leg.prismatic, 0, 0, 1);
    dJointSetSliderParam(leg.prismatic, dParamHiStop, spec.slider.upper_stop);
    dJointSetSliderParam(leg.prismatic, dParamLoStop, spec.slider.lower_stop);
    leg.lower_stop = spec.slider.lower_stop;
    legs_.push_back(leg);
  }
}

HopperModel::~HopperModel() { destroy(); }

void HopperModel::destroy() {
  if (contacts_) dJointGroupDestroy(contacts_);
  if (space_) dSpaceDestroy(space_);  // destroys its geoms
  if (world_) dWorldDestroy(world_);  // destroys bodies and joints
  contacts_ = nullptr;
  space_ = nullptr;
  world_ = nullptr;
}

void HopperModel::near_callback(void* self, dGeomID a, dGeomID b) {
  auto* model = static_cast<HopperModel*>(self);
  // No exception may unwind through dSpaceCollide (the space would stay
  // locked, and destroying it would fail): collide() throws it afterwards.
  try {
    model->handle_pair(a, b);
  } catch (const OdeError& e) {
    if (model->collide_error_.empty()) model->collide_error_ = e.what();
  }
}

void HopperModel::handle_pair(dGeomID a, dGeomID b) {
  // Robot parts never collide with each other: only with the ground.
  if (a != ground_ && b != ground_) return;
  dGeomID part = a == ground_ ? b : a;
  int n = dCollide(part, ground_, static_cast<int>(contact_buffer_.size()), contact_buffer_.data(),
                   sizeof(dContactGeom));
  if (n <= 0) return;
  if (part == body_geom_) body_contact_ = true;
  for (size_t i = 0; i < legs_.size(); ++i)
    if (part == legs_[i].slider_geom) foot_contact_[i] = true;

  dBodyID body = dGeomGetBody(part);
  for (int i = 0; i < n; ++i) {
    dContact contact{};
    contact.surface.mode = dContactBounce;
    contact.surface.mu = std::isinf(spec_.contact.friction) ? dInfinity : spec_.contact.friction;
    contact.surface.bounce = spec_.contact.bounce;
    contact.surface.bounce_vel = 0;
    if (spec_.contact.soft_cfm > 0) {
      contact.surface.mode |= dContactSoftCFM;
      contact.surface.soft_cfm = spec_.contact.soft_cfm;
    }
    contact.geom = contact_buffer_[i];
    dJointID joint = dJointCreateContact(world_, contacts_, &contact);
    dJointAttach(joint, body, nullptr);
  }
}

void HopperModel::collide() {
  foot_contact_.fill(false);
  body_contact_ = false;
  dSpaceCollide(space_, this, &HopperModel::near_callback);
  if (!collide_error_.empty()) throw OdeError(collide_error_);
}

Sensors HopperModel::read_sensors(double time) const {
  Sensors s;
  s.time = time;
  const dReal* p = dBodyGetPosition(body_);
  s.body_position = {p[0], p[1], p[2]};
  s.body_rotation = rotation_from_ode(dBodyGetRotation(body_));
  s.body_contact = body_contact_;
  s.leg_count = static_cast<int>(legs_.size());
  for (size_t i = 0; i < legs_.size(); ++i) {
    const Leg& leg = legs_[i];
    LegSensors& out = s.legs[i];
    if (spec_.dim == 2) {
      out.hip_angle = {dJointGetHingeAngle(leg.hip), 0.0};
    } else {
      out.hip_angle = {dJointGetUniversalAngle1(leg.hip), dJointGetUniversalAngle2(leg.hip)};
    }
    out.slider_position = dJointGetSliderPosition(leg.prismatic);
    out.foot_contact = foot_contact_[i];
  }
  return s;
}

void HopperModel::apply(const Command& command) {
  for (size_t i = 0; i < legs_.size(); ++i) {
    Leg& leg = legs_[i];
    const LegCommand& c = command.legs[i];
    if (spec_.dim == 2)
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
  dWorldStep(world_, spec_.sim.step);
  dJointGroupEmpty(contacts_);
}

BodyPoses HopperModel::poses() const {
  BodyPoses out;
  out.poses[out.count++] = pose_of(body_);
  for (const Leg& leg : legs_) {
    out.poses[out.count++] = pose_of(leg.leg);
    out.poses[out.count++] = pose_of(leg.slider);
  }
  return out;
}

Vec3 HopperModel::body_linear_velocity() const {
  const dReal* v = dBodyGetLinearVel(body_);
  return {v[0], v[1], v[2]};
}

}  // namespace hopsim
