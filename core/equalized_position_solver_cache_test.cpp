// SPDX-License-Identifier: MIT
// EqualizedPositionSolver keeps its body index from one step to the next: its results must be
// bit-identical to the pass with an index built afresh every step, also after a body is removed
// (the solver then re-indexes). Built on a plain Box2D world, as Physics does.
#include <gtest/gtest.h>

#include <box2d/box2d.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "core/equalized_position_solver.h"

namespace gs::detail {
namespace {

// A 6 x 0.2 m door (density 100 kg/m^2) hinged at its lower end to a static pivot, and 48 discs
// of radius 0.2 m packed to its left at 0.38 m pitch, so that they overlap each other and the door
// by 2 cm from the start and the pass has work at once.
struct Scene {
  std::unique_ptr<b2World> world = std::make_unique<b2World>(b2Vec2(0.0f, 0.0f));
  b2Body* door = nullptr;
  std::vector<b2Body*> discs;
};

Scene make_scene() {
  Scene s;
  b2BodyDef dd;
  dd.type = b2_dynamicBody;
  dd.position.Set(10.0f, 3.0f);
  dd.angle = 0.5f * b2_pi;
  s.door = s.world->CreateBody(&dd);
  b2PolygonShape box;
  box.SetAsBox(3.0f, 0.1f);
  s.door->CreateFixture(&box, 100.0f);
  b2BodyDef pd;
  pd.position.Set(10.0f, 0.0f);
  b2Body* pivot = s.world->CreateBody(&pd);
  b2RevoluteJointDef jd;
  jd.Initialize(pivot, s.door, pd.position);
  s.world->CreateJoint(&jd);
  b2CircleShape circle;
  circle.m_radius = 0.2f;
  for (int row = 0; row < 4; ++row) {
    for (int k = 0; k < 12; ++k) {
      b2BodyDef bd;
      bd.type = b2_dynamicBody;
      bd.position.Set(10.0f - 0.1f - 0.18f - 0.38f * std::sqrt(0.75f) * float(row),
                      1.0f + 0.38f * float(k) + (row % 2 ? 0.19f : 0.0f));
      b2Body* b = s.world->CreateBody(&bd);
      b->CreateFixture(&circle, 1.0f);
      s.discs.push_back(b);
    }
  }
  return s;
}

// One step as Physics takes it: overdamped discs pushed to the right by 5 N, Box2D without
// position iterations, then the pass.
void push(Scene& s) {
  for (b2Body* b : s.discs) {
    b->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
    b->ApplyForceToCenter(b2Vec2(5.0f, 0.0f), true);
  }
  s.door->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
  s.door->SetAngularVelocity(0.0f);
  s.world->Step(1.0f / 60.0f, 10, 0);
}

void expect_same_bodies(const Scene& a, const Scene& b, int step) {
  const b2Body* x = a.world->GetBodyList();
  const b2Body* y = b.world->GetBodyList();
  for (; x && y; x = x->GetNext(), y = y->GetNext()) {
    ASSERT_EQ(x->GetPosition().x, y->GetPosition().x) << "step " << step;
    ASSERT_EQ(x->GetPosition().y, y->GetPosition().y) << "step " << step;
    ASSERT_EQ(x->GetAngle(), y->GetAngle()) << "step " << step;
  }
  ASSERT_EQ(x, nullptr);
  ASSERT_EQ(y, nullptr);
}

TEST(EqualizedPositionSolverCache, BitIdenticalToAFreshIndexEveryStep) {
  Scene cached = make_scene(), fresh = make_scene();
  EqualizedPositionSolver solver(*cached.world);
  const float angle0 = cached.door->GetAngle();
  int sweeps_total = 0, corrected_steps = 0;
  for (int k = 0; k < 120; ++k) {
    if (k == 60) {  // remove a disc from both worlds: the cached solver must re-index
      cached.world->DestroyBody(cached.discs[20]);
      fresh.world->DestroyBody(fresh.discs[20]);
      cached.discs.erase(cached.discs.begin() + 20);
      fresh.discs.erase(fresh.discs.begin() + 20);
    }
    push(cached);
    push(fresh);
    const int sweeps_cached = solver.solve(*cached.world, 10);
    const int sweeps_fresh = solve_equalized_positions(*fresh.world, 10);
    ASSERT_EQ(sweeps_cached, sweeps_fresh) << "step " << k;
    sweeps_total += sweeps_cached;
    corrected_steps += sweeps_cached > 1 ? 1 : 0;
    expect_same_bodies(cached, fresh, k);
  }
  // The comparison means something only if the pass corrected overlaps and the door turned.
  std::printf("%d of 120 steps took more than one sweep, %d sweeps in all; door turned %.3f rad\n", corrected_steps,
              sweeps_total, double(std::abs(cached.door->GetAngle() - angle0)));
  EXPECT_GT(corrected_steps, 30);
  EXPECT_GT(sweeps_total, 120);
  EXPECT_GT(std::abs(cached.door->GetAngle() - angle0), 0.04f);
}

}  // namespace
}  // namespace gs::detail
