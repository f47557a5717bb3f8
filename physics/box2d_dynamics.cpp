#include "physics/box2d_dynamics.hpp"

#include <box2d/box2d.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "physics/box2d_contacts.hpp"
#include "physics/ideal_dynamics.hpp"

namespace hw {
namespace {

constexpr double kReportDeadband = 1e-4;  // reported speeds below this are exactly 0, cells/s and rad/s
constexpr float kDensity = 1.0f;          // kg per cell^2 (mass is irrelevant: forces scale with it)
constexpr float kFriction = 0.3f;         // between vehicles (only matters once they touch)

double deadband(double v) { return std::abs(v) < kReportDeadband ? 0.0 : v; }

/// Grid::delta without fmod, for coordinates in [0, L) (|b - a| < L): the controller calls it 4x per vehicle-step.
struct FastDelta {
  bool wrap;
  double l;
  double operator()(double a, double b) const {
    double d = b - a;
    if (wrap) {
      if (d > 0.5 * l) d -= l;
      else if (d < -0.5 * l) d += l;
    }
    return d;
  }
};

}  // namespace

const std::vector<ParamSpec>& box2d_param_specs() {
  static const std::vector<ParamSpec> specs = {
      {"pos_gain", 400.0, 0.0, 1e5, "kp: feedback on the position error along each axis, 1/s^2"},
      {"vel_gain", 40.0, 0.0, 1e4, "kd: feedback on the velocity error along each axis, 1/s"},
      {"heading_gain", 400.0, 0.0, 1e5, "feedback on the heading error, 1/s^2"},
      {"heading_rate_gain", 40.0, 0.0, 1e4, "feedback on the rotational speed error, 1/s"},
      {"force_margin", 0.25, 0.0, 10.0,
       "saturation: |F| <= m*u_max*(1+margin) per axis, |torque| <= I*alpha_max*(1+margin), fraction"},
      {"velocity_iterations", 8.0, 1.0, 100.0, "Box2D velocity solver iterations per step"},
      {"position_iterations", 3.0, 1.0, 100.0, "Box2D position solver iterations per step"},
  };
  return specs;
}

std::string box2d_def_problem(const DynamicsDef& def) {
  // Half of Box2D's per-step clamps, leaving room for feedback and contact impulses.
  if (def.limits.v_max * def.dt > 0.5 * b2_maxTranslation) {
    return "box2d: limits.v_max * physics.dt must be at most " + std::to_string(0.5 * b2_maxTranslation) +
           " cells per step (Box2D clamps motion at " + std::to_string(b2_maxTranslation) + ")";
  }
  if (def.limits.omega_max * def.dt > 0.5 * b2_maxRotation) {
    return "box2d: limits.omega_max * physics.dt must be at most " + std::to_string(0.5 * b2_maxRotation) +
           " rad per step (Box2D clamps rotation at pi/2)";
  }
  return "";
}

/// Per-vehicle tracking state: the reference and what the law commanded last step.
struct TrackState {
  VehicleState ref;     // reference state, advanced with the exact bang-bang profile
  double rx = 0.0;      // reference's mean x rate over the last step, cells/s
  double ry = 0.0;      // reference's mean y rate over the last step, cells/s
  double rth = 0.0;     // reference's mean heading rate over the last step, rad/s
  double ax = 0.0;      // commanded x acceleration of the last step, cells/s^2
  double ay = 0.0;      // commanded y acceleration, cells/s^2
  double alpha = 0.0;   // commanded rotational acceleration, rad/s^2
};

struct Box2dDynamics::Impl {
  DynamicsDef def;
  TrackingGains gains;
  int velocity_iterations = 8;
  int position_iterations = 3;
  std::unique_ptr<Box2dContactMonitor> contacts;  // declared before the world: destroyed after it
  std::unique_ptr<b2World> world;
  std::vector<b2Body*> bodies;     // vehicles, by index
  std::vector<b2Body*> obstacles;  // static boxes of blocked cells
  std::vector<TrackState> track;
};

Box2dDynamics::Box2dDynamics(const DynamicsDef& def, const ParamSet& params) : impl_(std::make_unique<Impl>()) {
  const auto& sp = box2d_param_specs();
  params.check_known(sp, "'physics' for the box2d backend");
  impl_->def = def;
  TrackingGains& g = impl_->gains;
  g.pos_gain = params.get(sp[0]);
  g.vel_gain = params.get(sp[1]);
  g.heading_gain = params.get(sp[2]);
  g.heading_rate_gain = params.get(sp[3]);
  g.margin = params.get(sp[4]);
  impl_->velocity_iterations = static_cast<int>(params.get(sp[5]));
  impl_->position_iterations = static_cast<int>(params.get(sp[6]));
}

Box2dDynamics::~Box2dDynamics() = default;

void Box2dDynamics::reset(std::span<const VehicleState> initial) {
  Impl& m = *impl_;
  m.world.reset();
  m.bodies.clear();
  m.track.clear();
  const double skin = b2_polygonRadius;  // Box2D inflates polygons by this: shrink the core box by it
  // The skinned box is the footprint with rounded corners: its AABB half-side never exceeds the half-diagonal.
  m.contacts = std::make_unique<Box2dContactMonitor>(m.def.grid, m.def.footprint.half_diagonal());
  m.world = std::make_unique<b2World>(b2Vec2(0.0f, 0.0f));
  m.world->SetAllowSleeping(false);
  m.world->SetContactListener(m.contacts.get());
  b2PolygonShape box;
  box.SetAsBox(static_cast<float>(0.5 * m.def.footprint.length - skin),
               static_cast<float>(0.5 * m.def.footprint.width - skin));
  b2FixtureDef fd;
  fd.shape = &box;
  fd.density = kDensity;
  fd.friction = kFriction;
  fd.restitution = 0.0f;
  // Obstacles (blocked cells): static unit boxes, so contacts with shelves and walls are counted too.
  m.obstacles.clear();
  if (m.def.grid.has_obstacles()) {
    b2PolygonShape cell;
    cell.SetAsBox(static_cast<float>(0.5 - skin), static_cast<float>(0.5 - skin));
    b2FixtureDef cf;
    cf.shape = &cell;
    cf.friction = kFriction;
    for (int c = 0; c < m.def.grid.cells(); ++c) {
      const Cell cc = m.def.grid.cell(c);
      if (!m.def.grid.blocked(cc)) continue;
      b2BodyDef bd;
      bd.type = b2_staticBody;
      bd.position.Set(static_cast<float>(cc.i + 0.5), static_cast<float>(cc.j + 0.5));
      bd.userData.pointer = kObstacleTag | static_cast<std::uintptr_t>(c);
      b2Body* b = m.world->CreateBody(&bd);
      b->CreateFixture(&cf);
      m.obstacles.push_back(b);
    }
  }
  m.contacts->set_obstacles(m.obstacles);
  for (std::size_t i = 0; i < initial.size(); ++i) {
    const VehicleState& s = initial[i];
    b2BodyDef bd;
    bd.type = b2_dynamicBody;
    bd.position.Set(static_cast<float>(s.x), static_cast<float>(s.y));
    bd.angle = static_cast<float>(s.theta);
    const bool along_x = orient_of(s.theta) == Orient::H;
    bd.linearVelocity.Set(static_cast<float>(along_x ? s.v : 0.0), static_cast<float>(along_x ? 0.0 : s.v));
    bd.angularVelocity = static_cast<float>(s.omega);
    bd.allowSleep = false;
    bd.awake = true;
    bd.userData.pointer = i;
    b2Body* b = m.world->CreateBody(&bd);
    b->CreateFixture(&fd);
    m.bodies.push_back(b);
    TrackState t;
    t.ref = s;
    t.rx = along_x ? s.v : 0.0;
    t.ry = along_x ? 0.0 : s.v;
    t.rth = s.omega;
    m.track.push_back(t);
  }
}

void Box2dDynamics::step(std::span<const MotionGoal> goals, double dt, std::span<VehicleState> states) {
  Impl& m = *impl_;
  const Grid& grid = m.def.grid;
  const Limits& lim = m.def.limits;
  const TrackingGains& g = m.gains;
  const double a_lim = lim.u_max * (1.0 + g.margin);
  const double alpha_lim = lim.alpha_max * (1.0 + g.margin);
  double peak = peak_force_ratio_;
  const FastDelta delta{grid.wrap(), static_cast<double>(grid.size())};
  // 1. Tracking law: advance each reference exactly, then push the body toward it.
  for (std::size_t i = 0; i < m.bodies.size(); ++i) {
    TrackState& t = m.track[i];
    b2Body* b = m.bodies[i];
    const VehicleState prev = t.ref;
    const MotionGoal& goal = goals[i];
    // A reference at rest on its goal stays there: skip the profile (most waiting vehicles).
    const bool settled = t.ref.v == 0.0 && t.ref.omega == 0.0 &&
                         (goal.kind == MotionGoal::Kind::Hold ||
                          (goal.kind == MotionGoal::Kind::Translate && t.ref.x == goal.x && t.ref.y == goal.y) ||
                          (goal.kind == MotionGoal::Kind::Rotate && t.ref.theta == goal.theta));
    if (!settled) ideal_advance(grid, lim, goal, dt, t.ref);
    const double nx = delta(prev.x, t.ref.x) / dt;
    const double ny = delta(prev.y, t.ref.y) / dt;
    const double nth = (t.ref.theta - prev.theta) / dt;
    const b2Vec2 p = b->GetPosition();
    const b2Vec2 vel = b->GetLinearVelocity();
    t.ax = tracking_accel(delta(p.x, prev.x), t.rx, nx, vel.x, dt, g.pos_gain, g.vel_gain, a_lim);
    t.ay = tracking_accel(delta(p.y, prev.y), t.ry, ny, vel.y, dt, g.pos_gain, g.vel_gain, a_lim);
    t.alpha = tracking_accel(prev.theta - b->GetAngle(), t.rth, nth, b->GetAngularVelocity(), dt, g.heading_gain,
                             g.heading_rate_gain, alpha_lim);
    t.rx = nx;
    t.ry = ny;
    t.rth = nth;
    peak = std::max(peak, std::max(std::abs(t.ax), std::abs(t.ay)) / lim.u_max);
    const double mass = b->GetMass();
    b->ApplyForceToCenter(b2Vec2(static_cast<float>(mass * t.ax), static_cast<float>(mass * t.ay)), false);
    b->ApplyTorque(static_cast<float>(b->GetInertia() * t.alpha), false);
  }
  peak_force_ratio_ = peak;
  // 2. Contacts across the seam at the poses Box2D's collision pass is about to see; then the step.
  m.contacts->scan_seam(m.bodies);
  const auto t0 = std::chrono::steady_clock::now();
  m.world->Step(static_cast<float>(dt), m.velocity_iterations, m.position_iterations);
  engine_time_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  m.contacts->finish_step();
  // 3. The torus seam (the only teleport; SetTransform keeps the velocities), then read the states back.
  const float l = static_cast<float>(grid.size());
  for (std::size_t i = 0; i < m.bodies.size(); ++i) {
    b2Body* b = m.bodies[i];
    b2Vec2 p = b->GetPosition();
    if (grid.wrap() && (p.x < 0.0f || p.x >= l || p.y < 0.0f || p.y >= l)) {
      for (float* c : {&p.x, &p.y}) {
        if (*c < 0.0f) *c += l;
        if (*c >= l) *c -= l;
        if (*c < 0.0f || *c >= l) *c = 0.0f;
      }
      b->SetTransform(p, b->GetAngle());
    }
    const TrackState& t = m.track[i];
    const b2Vec2 vel = b->GetLinearVelocity();
    VehicleState& s = states[i];
    s.x = p.x;
    s.y = p.y;
    s.theta = b->GetAngle();
    // Box2D's velocity is the mean over the step (symplectic Euler); the constant-acceleration motion with
    // that displacement ends the step at v + a*dt/2, which is what the rest of the simulator compares.
    const bool along_x = orient_of(s.theta) == Orient::H;
    s.v = deadband(along_x ? vel.x + 0.5 * t.ax * dt : vel.y + 0.5 * t.ay * dt);
    s.omega = deadband(b->GetAngularVelocity() + 0.5 * t.alpha * dt);
  }
}

long Box2dDynamics::vehicle_contacts() const { return impl_->contacts ? impl_->contacts->contacts() : 0; }

long Box2dDynamics::obstacle_contacts() const { return impl_->contacts ? impl_->contacts->obstacle_contacts() : 0; }

}  // namespace hw
