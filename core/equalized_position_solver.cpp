// SPDX-License-Identifier: MIT
// Box2dWeb 2.1a's equalized-mass position correction on a Box2D 2.4.1 world; see the header.
// Written from the published algorithms of both engines (Box2D 2.4.1's b2PositionSolverManifold
// and revolute point constraint, 2.1a's equalized masses and stop test), in float as Box2D does,
// so that a run stays bit-reproducible from its seed.
#include "core/equalized_position_solver.h"

#include <box2d/box2d.h>

#include <unordered_map>
#include <vector>

namespace gs::detail {
namespace {

struct BodyState {
  b2Body* body;
  b2Vec2 c;  // world centre of mass
  float a;   // angle
  b2Vec2 local_center;
  float m_eq, i_eq;    // 2.1a's equalized inverse mass (1 or 0) and inverse inertia (m / I)
  float inv_m, inv_i;  // real inverse mass and inertia (joints)
  bool moved = false;
  // The transform at angle q_angle: recomputed only when the angle changed (a disc pushed along
  // its normal keeps its angle), which saves most of the sines and cosines.
  float q_angle;
  b2Rot q;
  b2Transform transform() {
    if (a != q_angle) {
      q.Set(a);
      q_angle = a;
    }
    b2Transform xf;
    xf.q = q;
    xf.p = c - b2Mul(q, local_center);
    return xf;
  }
};

struct ContactPoints {
  int a, b;
  b2Manifold::Type type;
  b2Vec2 local_normal, local_point, local_points[b2_maxManifoldPoints];
  int count;
  float radius_a, radius_b;
};

struct Hinge {
  int a, b;
  b2Vec2 local_anchor_a, local_anchor_b;  // relative to the body origins
};

// Box2D 2.4.1's b2PositionSolverManifold: the world normal (A to B), point and separation of
// manifold point j at the bodies' current transforms.
void point_geometry(const ContactPoints& pc, const b2Transform& xf_a, const b2Transform& xf_b, int j, b2Vec2& normal,
                    b2Vec2& point, float& separation) {
  // Box2D has exactly these three manifold types; the defaults only keep the compiler from seeing
  // an unset output for a fourth.
  normal.SetZero();
  point.SetZero();
  separation = 0.0f;
  switch (pc.type) {
    case b2Manifold::e_circles: {
      b2Vec2 pa = b2Mul(xf_a, pc.local_point), pb = b2Mul(xf_b, pc.local_points[0]);
      normal = pb - pa;
      normal.Normalize();  // leaves a zero vector unchanged, as Box2D does
      point = 0.5f * (pa + pb);
      separation = b2Dot(pb - pa, normal) - pc.radius_a - pc.radius_b;
      break;
    }
    case b2Manifold::e_faceA: {
      normal = b2Mul(xf_a.q, pc.local_normal);
      b2Vec2 plane = b2Mul(xf_a, pc.local_point), clip = b2Mul(xf_b, pc.local_points[j]);
      separation = b2Dot(clip - plane, normal) - pc.radius_a - pc.radius_b;
      point = clip;
      break;
    }
    case b2Manifold::e_faceB: {
      normal = b2Mul(xf_b.q, pc.local_normal);
      b2Vec2 plane = b2Mul(xf_b, pc.local_point), clip = b2Mul(xf_a, pc.local_points[j]);
      separation = b2Dot(clip - plane, normal) - pc.radius_a - pc.radius_b;
      point = clip;
      normal = -normal;
      break;
    }
  }
}

}  // namespace

struct EqualizedPositionSolver::Impl {
  int body_count = -1, joint_count = -1;  // the world's counts when it was indexed
  // Per body in the world's list order: its constant part (masses, local centre); the positions
  // are filled in every step.
  std::vector<BodyState> initial;
  std::unordered_map<const b2Body*, int> index;
  std::vector<Hinge> hinges;
  // Scratch, kept to save the allocations.
  std::vector<BodyState> bodies;
  std::vector<ContactPoints> contacts;

  void build(b2World& world);
};

void EqualizedPositionSolver::Impl::build(b2World& world) {
  body_count = world.GetBodyCount();
  joint_count = world.GetJointCount();
  initial.clear();
  initial.reserve(std::size_t(body_count));
  index.clear();
  index.reserve(std::size_t(body_count) * 2);
  for (b2Body* b = world.GetBodyList(); b; b = b->GetNext()) {
    BodyState s{};
    s.body = b;
    s.local_center = b->GetLocalCenter();
    const bool dynamic = b->GetType() == b2_dynamicBody && b->GetMass() > 0.0f;
    s.inv_m = dynamic ? 1.0f / b->GetMass() : 0.0f;
    const float inertia_about_center = b->GetInertia() - b->GetMass() * b2Dot(s.local_center, s.local_center);
    s.inv_i = dynamic && !b->IsFixedRotation() && inertia_about_center > 0.0f ? 1.0f / inertia_about_center : 0.0f;
    s.m_eq = dynamic ? 1.0f : 0.0f;
    s.i_eq = dynamic ? b->GetMass() * s.inv_i : 0.0f;
    index.emplace(b, int(initial.size()));
    initial.push_back(s);
  }
  hinges.clear();
  for (b2Joint* j = world.GetJointList(); j; j = j->GetNext()) {
    if (j->GetType() != e_revoluteJoint) continue;  // the friction joint has no position constraint
    auto* r = static_cast<b2RevoluteJoint*>(j);
    hinges.push_back({index.at(j->GetBodyA()), index.at(j->GetBodyB()), r->GetLocalAnchorA(), r->GetLocalAnchorB()});
  }
}

EqualizedPositionSolver::EqualizedPositionSolver(b2World& world) : impl_(std::make_unique<Impl>()) {
  impl_->build(world);
}

EqualizedPositionSolver::~EqualizedPositionSolver() = default;

int solve_equalized_positions(b2World& world, int iterations) {
  EqualizedPositionSolver solver(world);
  return solver.solve(world, iterations);
}

int EqualizedPositionSolver::solve(b2World& world, int iterations) {
  if (iterations <= 0) return 0;
  Impl& m = *impl_;
  if (world.GetBodyCount() != m.body_count || world.GetJointCount() != m.joint_count) m.build(world);
  // The bodies' positions at the end of Box2D's step.
  std::vector<BodyState>& bodies = m.bodies;
  bodies = m.initial;
  for (BodyState& s : bodies) {
    s.c = s.body->GetWorldCenter();
    s.a = s.body->GetAngle();
    s.q_angle = s.a;
    s.q.Set(s.a);
  }

  std::vector<ContactPoints>& contacts = m.contacts;
  contacts.clear();
  for (b2Contact* c = world.GetContactList(); c; c = c->GetNext()) {
    if (!c->IsTouching() || !c->IsEnabled()) continue;
    const b2Fixture *fa = c->GetFixtureA(), *fb = c->GetFixtureB();
    if (fa->IsSensor() || fb->IsSensor()) continue;
    const b2Manifold* manifold = c->GetManifold();
    if (manifold->pointCount == 0) continue;
    ContactPoints pc;
    pc.a = m.index.at(fa->GetBody());
    pc.b = m.index.at(fb->GetBody());
    if (bodies[std::size_t(pc.a)].m_eq == 0.0f && bodies[std::size_t(pc.b)].m_eq == 0.0f) continue;
    pc.type = manifold->type;
    pc.local_normal = manifold->localNormal;
    pc.local_point = manifold->localPoint;
    pc.count = manifold->pointCount;
    for (int j = 0; j < manifold->pointCount; ++j) pc.local_points[j] = manifold->points[j].localPoint;
    pc.radius_a = fa->GetShape()->m_radius;
    pc.radius_b = fb->GetShape()->m_radius;
    contacts.push_back(pc);
  }

  const std::vector<Hinge>& hinges = m.hinges;
  if (contacts.empty() && hinges.empty()) return 0;

  int sweeps = 0;
  for (int it = 0; it < iterations; ++it) {
    ++sweeps;
    // Contacts: 2.1a's rule, C = clamp(beta (s + slop), -max_correction, 0), shared by
    // equalized masses.
    float min_separation = 0.0f;
    for (const ContactPoints& pc : contacts) {
      BodyState& A = bodies[std::size_t(pc.a)];
      BodyState& B = bodies[std::size_t(pc.b)];
      for (int j = 0; j < pc.count; ++j) {
        const b2Transform xf_a = A.transform(), xf_b = B.transform();
        b2Vec2 normal, point;
        float separation;
        point_geometry(pc, xf_a, xf_b, j, normal, point, separation);
        const b2Vec2 ra = point - A.c, rb = point - B.c;
        min_separation = b2Min(min_separation, separation);
        const float C = b2Clamp(b2_baumgarte * (separation + b2_linearSlop), -b2_maxLinearCorrection, 0.0f);
        const float rna = b2Cross(ra, normal), rnb = b2Cross(rb, normal);
        const float K = A.m_eq + B.m_eq + A.i_eq * rna * rna + B.i_eq * rnb * rnb;
        const float impulse = K > 0.0f ? -C / K : 0.0f;
        if (impulse == 0.0f) continue;
        const b2Vec2 P = impulse * normal;
        A.c -= A.m_eq * P;
        A.a -= A.i_eq * b2Cross(ra, P);
        B.c += B.m_eq * P;
        B.a += B.i_eq * b2Cross(rb, P);
        A.moved = A.moved || A.m_eq > 0.0f;
        B.moved = B.moved || B.m_eq > 0.0f;
      }
    }
    // Hinges: Box2D 2.4.1's revolute point constraint (no limit, no motor), real masses.
    bool hinges_ok = true;
    for (const Hinge& h : hinges) {
      BodyState& A = bodies[std::size_t(h.a)];
      BodyState& B = bodies[std::size_t(h.b)];
      const b2Vec2 ra = b2Mul(A.transform().q, h.local_anchor_a - A.local_center);
      const b2Vec2 rb = b2Mul(B.transform().q, h.local_anchor_b - B.local_center);
      const b2Vec2 C = B.c + rb - A.c - ra;
      hinges_ok = hinges_ok && C.Length() <= b2_linearSlop;
      const float ma = A.inv_m, mb = B.inv_m, ia = A.inv_i, ib = B.inv_i;
      b2Mat22 K;
      K.ex.x = ma + mb + ia * ra.y * ra.y + ib * rb.y * rb.y;
      K.ex.y = -ia * ra.x * ra.y - ib * rb.x * rb.y;
      K.ey.x = K.ex.y;
      K.ey.y = ma + mb + ia * ra.x * ra.x + ib * rb.x * rb.x;
      const b2Vec2 impulse = -K.Solve(C);
      A.c -= ma * impulse;
      A.a -= ia * b2Cross(ra, impulse);
      B.c += mb * impulse;
      B.a += ib * b2Cross(rb, impulse);
      A.moved = A.moved || ma > 0.0f;
      B.moved = B.moved || mb > 0.0f;
    }
    if (min_separation > -1.5f * b2_linearSlop && hinges_ok) break;  // 2.1a's stop test
  }

  for (BodyState& s : bodies) {
    if (!s.moved) continue;
    const b2Transform xf = s.transform();
    s.body->SetTransform(xf.p, s.a);
  }
  return sweeps;
}

}  // namespace gs::detail
