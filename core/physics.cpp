// SPDX-License-Identifier: MIT
#include "core/physics.h"

#include <box2d/box2d.h>

#include <cmath>

#include "core/equalized_position_solver.h"
#include "core/kilobot.h"

namespace gs {
namespace {

// Body user data: 0 = static scenery, 1 = object, 2 + i = robot i.
constexpr uintptr_t kTagObject = 1;
constexpr uintptr_t kTagRobot0 = 2;

b2Vec2 to_b2(Vec2 v) { return {static_cast<float>(v.x), static_cast<float>(v.y)}; }
Vec2 from_b2(b2Vec2 v) { return {v.x, v.y}; }

// Sums the robots' contact impulses on the object during one step (Box2D reports them after
// the velocity solver, per manifold point). Keeping sum F and sum p x F lets the torque be
// taken about any point afterwards: tau = sum(p x F) - about x sum(F).
class ImpulseListener : public b2ContactListener {
 public:
  double inv_dt = 60.0;
  Vec2 force_sum;
  double moment_sum = 0.0;  // sum of p x F about the origin
  void reset() {
    force_sum = {};
    moment_sum = 0.0;
  }
  void PostSolve(b2Contact* contact, const b2ContactImpulse* impulse) override {
    uintptr_t ta = contact->GetFixtureA()->GetBody()->GetUserData().pointer;
    uintptr_t tb = contact->GetFixtureB()->GetBody()->GetUserData().pointer;
    double sign;
    if (tb == kTagObject && ta >= kTagRobot0) sign = 1.0;        // normal points A -> B: force on B
    else if (ta == kTagObject && tb >= kTagRobot0) sign = -1.0;  // object is A: it receives -F
    else return;
    b2WorldManifold wm;
    contact->GetWorldManifold(&wm);
    Vec2 n = from_b2(wm.normal), t{n.y, -n.x};  // Box2D's tangent = cross(normal, 1)
    for (int k = 0; k < impulse->count; ++k) {
      Vec2 p = from_b2(wm.points[k]);
      Vec2 f = (sign * inv_dt) * (impulse->normalImpulses[k] * n + impulse->tangentImpulses[k] * t);
      force_sum = force_sum + f;
      moment_sum += cross(p, f);
    }
  }
};

}  // namespace

struct Physics::Impl {
  Scenario sc;
  b2World world{b2Vec2(0.0f, 0.0f)};
  b2Body* ground = nullptr;
  b2Body* object = nullptr;
  std::vector<b2Body*> robots;
  ImpulseListener listener;
  // physics.position_correction = equalized: the pass, with its body index built once.
  std::unique_ptr<detail::EqualizedPositionSolver> equalized;
};

Physics::Physics(const Scenario& s, const std::vector<Vec2>& starts) : impl_(std::make_unique<Impl>()) {
  auto& m = *impl_;
  m.sc = s;
  m.world.SetContactListener(&m.listener);
  m.world.SetContinuousPhysics(s.physics.continuous);
  m.listener.inv_dt = 1.0 / s.physics.dt_s;
  const bool lights = s.physics.input == RobotInput::lights;
  // Kilobots crawl at about 1 cm/s, Box2D's sleep tolerance: never let them or the object sleep.
  if (lights) m.world.SetAllowSleeping(false);

  // Walls: one static body, four boxes whose inner faces are wall_inset_m inside the workspace.
  const auto& w = s.workspace;
  b2BodyDef gd;
  m.ground = m.world.CreateBody(&gd);
  const double t = 2.0, in = w.wall_inset_m;
  struct Box {
    double cx, cy, hx, hy;
  } walls[] = {
      {w.width_m / 2, in - t, w.width_m / 2 + 2 * t, t},                // bottom
      {w.width_m / 2, w.height_m - in + t, w.width_m / 2 + 2 * t, t},   // top
      {in - t, w.height_m / 2, t, w.height_m / 2 + 2 * t},              // left
      {w.width_m - in + t, w.height_m / 2, t, w.height_m / 2 + 2 * t},  // right
  };
  for (const auto& b : walls) {
    b2PolygonShape shape;
    shape.SetAsBox(float(b.hx), float(b.hy), b2Vec2(float(b.cx), float(b.cy)), 0.0f);
    b2FixtureDef fd;
    fd.shape = &shape;
    fd.friction = float(w.wall_friction);
    fd.restitution = float(w.wall_restitution);
    m.ground->CreateFixture(&fd);
  }

  // The object: a box with its major axis along the body's local x, so body angle = O_theta.
  const auto& o = s.object;
  const auto& p = s.physics;
  if (o.kind != ObjectKind::none) {
    Vec2 centre{o.x_m, o.y_m};
    if (o.kind == ObjectKind::door) centre = Vec2{o.pivot_x_m, o.pivot_y_m} + (o.length_m / 2) * dir(o.theta_rad);
    b2BodyDef bd;
    bd.type = b2_dynamicBody;
    bd.position = to_b2(centre);
    bd.angle = float(o.theta_rad);
    if (p.object_contact == ObjectContact::damped) {
      bd.linearDamping = float(p.object_damping_per_s);
      bd.angularDamping = float(p.object_damping_per_s);
    }
    bd.userData.pointer = kTagObject;
    m.object = m.world.CreateBody(&bd);
    b2PolygonShape shape;
    shape.SetAsBox(float(o.length_m / 2), float(o.width_m / 2));
    b2FixtureDef fd;
    fd.shape = &shape;
    fd.density = float(o.density_kg_m2);
    fd.friction = float(o.friction);
    fd.restitution = float(o.restitution);
    m.object->CreateFixture(&fd);

    if (o.kind == ObjectKind::door) {
      b2BodyDef pd;
      pd.position = b2Vec2(float(o.pivot_x_m), float(o.pivot_y_m));
      b2Body* pivot = m.world.CreateBody(&pd);
      b2CircleShape circle;
      circle.m_radius = float(o.pivot_radius_m);
      b2FixtureDef pfd;
      pfd.shape = &circle;
      pfd.density = float(o.density_kg_m2);
      pivot->CreateFixture(&pfd);
      b2RevoluteJointDef jd;
      jd.Initialize(pivot, m.object, pd.position);  // joined bodies do not collide
      m.world.CreateJoint(&jd);
    }
    if (p.object_contact == ObjectContact::coulomb) {
      // Box2D's top-down friction: a friction joint to the ground (apply_force.cpp recipe).
      b2FrictionJointDef fj;
      fj.Initialize(m.ground, m.object, m.object->GetWorldCenter());
      fj.collideConnected = true;
      double mass = m.object->GetMass(), inertia = m.object->GetInertia();
      double r_eff = std::sqrt(2.0 * inertia / mass);
      fj.maxForce = float(p.object_ground_friction * mass * p.gravity_mps2);
      fj.maxTorque = float(p.object_ground_friction * mass * p.gravity_mps2 * r_eff);
      m.world.CreateJoint(&fj);
    }
  }

  // Robots, in index order.
  const auto& r = s.robots;
  b2CircleShape circle;
  circle.m_radius = float(r.radius_m);
  b2FixtureDef fd;
  fd.shape = &circle;
  fd.density = float(r.density_kg_m2);
  fd.friction = float(r.friction);
  fd.restitution = float(r.restitution);
  const double robot_damping =
      lights ? kilobot::box2d_damping_per_s(s.kilobot.response_time_s, p.dt_s) : p.robot_damping_per_s;
  m.robots.reserve(starts.size());
  for (std::size_t i = 0; i < starts.size(); ++i) {
    b2BodyDef bd;
    bd.type = b2_dynamicBody;
    bd.position = to_b2(starts[i]);
    bd.linearDamping = float(robot_damping);
    bd.angularDamping = float(robot_damping);
    bd.userData.pointer = kTagRobot0 + i;
    b2Body* b = m.world.CreateBody(&bd);
    b->CreateFixture(&fd);
    m.robots.push_back(b);
  }
  if (p.position_correction == PositionCorrection::equalized)
    m.equalized = std::make_unique<detail::EqualizedPositionSolver>(m.world);
}

Physics::~Physics() = default;

void Physics::step() {
  auto& m = *impl_;
  if (m.object && m.sc.physics.object_contact == ObjectContact::quasistatic) {
    m.object->SetLinearVelocity(b2Vec2(0, 0));
    m.object->SetAngularVelocity(0);
  }
  m.listener.reset();
  const auto& p = m.sc.physics;
  if (p.position_correction == PositionCorrection::equalized) {
    m.world.Step(float(p.dt_s), p.velocity_iterations, 0);
    m.equalized->solve(m.world, p.position_iterations);
  } else {
    m.world.Step(float(p.dt_s), p.velocity_iterations, p.position_iterations);
  }
}

int Physics::robot_count() const { return static_cast<int>(impl_->robots.size()); }
Vec2 Physics::robot_position(int i) const { return from_b2(impl_->robots[std::size_t(i)]->GetPosition()); }
Vec2 Physics::robot_velocity(int i) const { return from_b2(impl_->robots[std::size_t(i)]->GetLinearVelocity()); }
void Physics::set_robot_velocity(int i, Vec2 v) { impl_->robots[std::size_t(i)]->SetLinearVelocity(to_b2(v)); }
void Physics::apply_robot_force(int i, Vec2 f) { impl_->robots[std::size_t(i)]->ApplyForceToCenter(to_b2(f), true); }
double Physics::robot_mass_kg() const { return impl_->robots.empty() ? 0.0 : impl_->robots[0]->GetMass(); }

bool Physics::has_object() const { return impl_->object != nullptr; }
Pose Physics::object_pose() const {
  if (!impl_->object) return {};
  auto c = impl_->object->GetWorldCenter();
  return {c.x, c.y, impl_->object->GetAngle()};
}

void Physics::touching(std::vector<std::pair<int, int>>& pairs, std::vector<int>& on_object) const {
  pairs.clear();
  on_object.clear();
  for (b2Contact* c = impl_->world.GetContactList(); c; c = c->GetNext()) {
    if (!c->IsTouching()) continue;
    uintptr_t ta = c->GetFixtureA()->GetBody()->GetUserData().pointer;
    uintptr_t tb = c->GetFixtureB()->GetBody()->GetUserData().pointer;
    if (ta >= kTagRobot0 && tb >= kTagRobot0) {
      int i = int(ta - kTagRobot0), j = int(tb - kTagRobot0);
      pairs.emplace_back(std::min(i, j), std::max(i, j));
    } else if (ta == kTagObject && tb >= kTagRobot0) {
      on_object.push_back(int(tb - kTagRobot0));
    } else if (tb == kTagObject && ta >= kTagRobot0) {
      on_object.push_back(int(ta - kTagRobot0));
    }
  }
}

double Physics::robot_contact_torque(Vec2 about) const {
  const auto& l = impl_->listener;
  return l.moment_sum - cross(about, l.force_sum);
}

}  // namespace gs
