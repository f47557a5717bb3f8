#include "physics/box2d_alone.hpp"

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numeric>
#include <vector>

#include "src/core/rng.hpp"

namespace hw {

long box2d_alone_run(const Box2dAloneDef& def, double seconds) {
  const long cells = static_cast<long>(def.grid) * def.grid;
  const long n = std::clamp(def.boxes, 0L, cells);
  Rng rng(def.seed);
  std::vector<long> cell(static_cast<std::size_t>(cells));
  std::iota(cell.begin(), cell.end(), 0L);
  for (long k = 0; k < n; ++k) std::swap(cell[k], cell[k + static_cast<long>(rng.below(cells - k))]);
  auto world = std::make_unique<b2World>(b2Vec2(0.0f, 0.0f));
  world->SetAllowSleeping(false);
  b2PolygonShape box;
  box.SetAsBox(static_cast<float>(0.5 * def.length - b2_polygonRadius),
               static_cast<float>(0.5 * def.width - b2_polygonRadius));
  b2FixtureDef fd;
  fd.shape = &box;
  fd.density = 1.0f;
  fd.friction = 0.3f;
  std::vector<b2Body*> bodies;
  bodies.reserve(static_cast<std::size_t>(n));
  for (long k = 0; k < n; ++k) {
    b2BodyDef bd;
    bd.type = b2_dynamicBody;
    bd.position.Set(static_cast<float>(cell[k] % def.grid + 0.5), static_cast<float>(cell[k] / def.grid + 0.5));
    bd.angle = rng.below(2) ? static_cast<float>(0.5 * 3.14159265358979) : 0.0f;
    bd.linearVelocity.Set(static_cast<float>(def.speed), 0.0f);
    bd.allowSleep = false;
    b2Body* b = world->CreateBody(&bd);
    b->CreateFixture(&fd);
    bodies.push_back(b);
  }
  const long steps = std::lround(seconds / def.dt);
  const float kd = static_cast<float>(0.4 / def.dt);
  for (long s = 0; s < steps; ++s) {
    for (b2Body* b : bodies) {
      const float m = b->GetMass();
      b->ApplyForceToCenter(b2Vec2(m * kd * (static_cast<float>(def.speed) - b->GetLinearVelocity().x), 0.0f), false);
      b->ApplyTorque(0.0f, false);
    }
    world->Step(static_cast<float>(def.dt), def.velocity_iterations, def.position_iterations);
  }
  return steps;
}

}  // namespace hw
