#include "physics/box2d_dynamics.hpp"

#include <box2d/box2d.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "physics/box2d_contacts.hpp"
#include "physics/box2d_mismatch.hpp"
#include "physics/ideal_dynamics.hpp"
#include "src/core/input_error.hpp"
#include "src/core/rng.hpp"

namespace hw {
namespace {

constexpr double kReportDeadband = 1e-4;  // reported speeds below this are exactly 0, cells/s and rad/s
constexpr float kDensity = 1.0f;          // kg per cell^2 (mass is irrelevant: forces scale with it)
constexpr float kFriction = 0.3f;         // between vehicles (only matters once they touch)

// A vehicle whose reference rests on its goal is put to sleep (Box2D then neither integrates it nor moves its
// broad-phase proxy, and the law is not evaluated) once its body is this close to the reference and this slow.
// The errors are at the float noise of the hold (~1e-6 cells); a sleeping body stays exactly where it is.
// Box2D wakes it in the step an awake body touches it (island search), and a new goal wakes it here.
// Box2D's narrow phase skips pairs of two sleeping bodies, so a body with any contact pair (fattened AABBs
// overlapping, touching or not) stays awake, and none sleeps before the first step has built the pairs: every
// pair that can start touching then has an awake member, and the touch is counted the step it begins.
constexpr double kSleepPosTol = 2e-5;  // position error per axis, cells; heading error, rad
constexpr double kSleepVelTol = 1e-4;  // speed per axis, cells/s; rotational speed, rad/s (= the report deadband)

constexpr std::uint64_t kNoiseSalt = 0x0A15E5E7502ull;  // sensor-noise stream seed = scenario seed ^ this

double deadband(double v) { return std::abs(v) < kReportDeadband ? 0.0 : v; }

/// Standard normal draw (Box-Muller, one of the pair), deterministic on every platform.
double gaussian(Rng& rng) {
  const double u1 = 1.0 - rng.uniform();  // (0, 1]
  const double u2 = rng.uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
}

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
  static const std::vector<ParamSpec> specs = [] {
    std::vector<ParamSpec> out = {
      {"pos_gain", 400.0, 0.0, 1e6, "kp: feedback on the position error along each axis, 1/s^2 (default 4e-2/dt^2)"},
      {"vel_gain", 40.0, 0.0, 1e4, "kd: feedback on the velocity error along each axis, 1/s (default 0.4/dt)"},
      {"heading_gain", 400.0, 0.0, 1e6, "feedback on the heading error, 1/s^2 (default 4e-2/dt^2)"},
      {"heading_rate_gain", 40.0, 0.0, 1e4, "feedback on the rotational speed error, 1/s (default 0.4/dt)"},
      {"force_margin", 0.25, 0.0, 10.0,
       "saturation: |F| <= m*u_max*(1+margin) per axis, |torque| <= I*alpha_max*(1+margin), fraction"},
      {"velocity_iterations", 8.0, 1.0, 100.0, "Box2D velocity solver iterations per step"},
      {"position_iterations", 3.0, 1.0, 100.0, "Box2D position solver iterations per step"},
      {"sleep", 1.0, 0.0, 1.0,
       "1: a vehicle resting on its goal sleeps (Box2D skips it) until a new goal or a touch wakes it; 0: never"},
      {"pose_filter", 0.02, 1e-4, 1.0,
       "with position_noise/heading_noise: the controller's pose estimate follows the measured velocity (odometry) "
       "and moves this fraction of the way to each noisy pose fix per step; 1: the raw fix, fraction"},
    };
    for (const ParamSpec& m : mismatch_param_specs()) out.push_back(m);
    return out;
  }();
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
  double cx = 0.0;      // reference's end-of-step minus mean x rate over the last step, cells/s
  double cy = 0.0;      // the same along y, cells/s
  double cth = 0.0;     // the same for the heading, rad/s
};

/// Per-vehicle state of the model mismatch (only allocated when some vehicle is not nominal).
struct MismatchState {
  Mismatch m;                       // how this body differs from the controller's model
  double mass = 0.0;                // the controller's (nominal) mass, kg
  double inertia = 0.0;             // the controller's (nominal) rotational inertia, kg cell^2
  std::vector<float> pending;       // delayed commands, 3 per step (Fx, Fy, torque), oldest at `head`
  std::size_t head = 0;             // index (in commands) of the oldest pending command
  double ex = 0.0;                  // the controller's pose estimate (noisy fixes filtered with odometry): x, cells
  double ey = 0.0;                  // ... y, cells
  double eth = 0.0;                 // ... heading, rad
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
  bool sleep = true;     // vehicles resting on their goal may sleep (parameter "sleep")
  bool stepped = false;  // the world has been stepped since reset (its contact pairs exist)
  ParamSet params;                 // the backend's parameters (mismatch keys are resolved per vehicle at reset)
  std::vector<MismatchState> mis;  // per vehicle; empty when every body is nominal (the unchanged code path)
  bool noise = false;              // some vehicle reads a noisy pose
  double pose_filter = 1.0;        // the estimate's step toward each noisy fix (parameter "pose_filter"), fraction
  Rng noise_rng;                   // the sensor-noise stream (seeded from the scenario seed at reset)
};

Box2dDynamics::Box2dDynamics(const DynamicsDef& def, const ParamSet& params) : impl_(std::make_unique<Impl>()) {
  const auto& sp = box2d_param_specs();
  {
    std::vector<ParamSpec> known = sp;
    for (const ParamSpec& s : mismatch_spread_specs()) known.push_back(s);
    params.check_known(known, "'physics' for the box2d backend");
  }
  check_mismatch(params);
  impl_->params = params;
  impl_->def = def;
  TrackingGains& g = impl_->gains;
  // Defaults scale with the step so that the discrete closed loop keeps the same poles per step (0.87, 0.69)
  // at any dt: kp = 0.04/dt^2, kd = 0.4/dt (400 and 40 at dt = 0.01).
  const double dt = def.dt;
  auto gain = [&](const ParamSpec& spec, double scaled_default) {
    return params.values.count(spec.key) ? params.get(spec) : scaled_default;
  };
  g.pos_gain = gain(sp[0], sp[0].def * (0.01 * 0.01) / (dt * dt));
  g.vel_gain = gain(sp[1], sp[1].def * 0.01 / dt);
  g.heading_gain = gain(sp[2], sp[2].def * (0.01 * 0.01) / (dt * dt));
  g.heading_rate_gain = gain(sp[3], sp[3].def * 0.01 / dt);
  g.margin = params.get(sp[4]);
  // Symplectic Euler with this PD law is stable iff kd*dt < 2 and kp*dt^2 + 2*kd*dt < 4 (Jury test).
  for (int k = 0; k < 2; ++k) {
    const double kp = k == 0 ? g.pos_gain : g.heading_gain;
    const double kd = k == 0 ? g.vel_gain : g.heading_rate_gain;
    if (kd * dt >= 2.0 || kp * dt * dt + 2.0 * kd * dt >= 4.0) {
      const ParamSpec& key = sp[k == 0 ? 0 : 2];
      const auto it = params.values.find(key.key);
      const int line = it == params.values.end() ? 0 : it->second.line;
      const int col = it == params.values.end() ? 0 : it->second.col;
      throw InputError(params.file, line, col,
                       std::string("box2d: gains '") + key.key + "'/'" + sp[k == 0 ? 1 : 3].key +
                           "' make the tracking loop unstable at dt = " + std::to_string(dt) +
                           " s (need kd*dt < 2 and kp*dt^2 + 2*kd*dt < 4)");
    }
  }
  impl_->velocity_iterations = static_cast<int>(params.get(sp[5]));
  impl_->position_iterations = static_cast<int>(params.get(sp[6]));
  impl_->sleep = params.get(sp[7]) != 0.0;
  impl_->pose_filter = params.get(sp[8]);
  // With sensor noise the body follows its estimate, whose error (an AR(1) of gain k on white noise sigma) has the
  // standard deviation sigma*sqrt(k/(2-k)): arrival within 3 of those, rest within 10 of those per second.
  const double sigma = std::max(mismatch_max(params, "position_noise"), mismatch_max(params, "heading_noise"));
  if (sigma > 0.0) {
    const double k = impl_->pose_filter;
    const double est = sigma * std::sqrt(k / (2.0 - k));
    arrive_tol_ = std::max(kNominalTol, 3.0 * est);
    rest_tol_ = std::max(kNominalTol, 10.0 * est);
  }
}

Box2dDynamics::~Box2dDynamics() = default;

void Box2dDynamics::reset(std::span<const VehicleState> initial) {
  Impl& m = *impl_;
  m.world.reset();
  m.bodies.clear();
  m.track.clear();
  m.stepped = false;
  m.mis.clear();
  m.noise = false;
  {
    std::vector<Mismatch> all = resolve_mismatch(m.params, static_cast<int>(initial.size()), m.def.seed);
    bool any = false;
    for (const Mismatch& x : all) any = any || !x.nominal();
    if (any) {
      m.mis.resize(all.size());
      for (std::size_t i = 0; i < all.size(); ++i) {
        m.mis[i].m = all[i];
        m.mis[i].pending.assign(3 * static_cast<std::size_t>(all[i].delay_steps), 0.0f);
        m.noise = m.noise || all[i].position_noise > 0.0 || all[i].heading_noise > 0.0;
      }
    }
    m.noise_rng = Rng(m.def.seed ^ kNoiseSalt);
  }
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
    if (!m.mis.empty()) {
      bd.linearDamping = static_cast<float>(m.mis[i].m.linear_damping);
      bd.angularDamping = static_cast<float>(m.mis[i].m.angular_damping);
    }
    b2Body* b = m.world->CreateBody(&bd);
    if (m.mis.empty()) {
      b->CreateFixture(&fd);
    } else {
      b2FixtureDef heavy = fd;
      heavy.density = static_cast<float>(kDensity * m.mis[i].m.mass_scale);
      b->CreateFixture(&heavy);
      // The controller's model: the nominal body (density kDensity).
      m.mis[i].mass = b->GetMass() / m.mis[i].m.mass_scale;
      m.mis[i].inertia = b->GetInertia() / m.mis[i].m.mass_scale;
      // The pose estimate starts at the known start pose (a vehicle is placed, or docked, at a cell centre).
      m.mis[i].ex = s.x;
      m.mis[i].ey = s.y;
      m.mis[i].eth = s.theta;
    }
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
  // 1. Tracking law: advance each reference exactly, then push the body toward it. The same pass notes the bodies
  // near the torus seam for step 2 (forces move no body: the poses Box2D's collision pass is about to see).
  Box2dContactMonitor& seam = *m.contacts;
  seam.begin_seam();
  for (std::size_t i = 0; i < m.bodies.size(); ++i) {
    TrackState& t = m.track[i];
    b2Body* b = m.bodies[i];
    const b2Vec2 p = b->GetPosition();
    seam.note_body(b, p);
    const VehicleState prev = t.ref;
    const MotionGoal& goal = goals[i];
    // A reference at rest on its goal stays there: skip the profile (most waiting vehicles).
    const bool settled = t.ref.v == 0.0 && t.ref.omega == 0.0 &&
                         (goal.kind == MotionGoal::Kind::Hold ||
                          (goal.kind == MotionGoal::Kind::Translate && t.ref.x == goal.x && t.ref.y == goal.y) ||
                          (goal.kind == MotionGoal::Kind::Rotate && t.ref.theta == goal.theta));
    if (settled && !b->IsAwake()) continue;  // asleep on its goal: nothing to command (see kSleepPosTol)
    if (!settled) {
      ideal_advance(grid, lim, goal, dt, t.ref);
      b->SetAwake(true);  // forces on a sleeping body are ignored
    }
    const double nx = delta(prev.x, t.ref.x) / dt;
    const double ny = delta(prev.y, t.ref.y) / dt;
    const double nth = (t.ref.theta - prev.theta) / dt;
    const b2Vec2 vel = b->GetLinearVelocity();
    if (m.noise) {
      // The controller reads the pose with noise (the body, the sleep test and the reported state keep the truth)
      // and steers by its estimate: the estimate was advanced by the measured velocity after the last step
      // (odometry) and now moves the fraction pose_filter of the way to the noisy fix (a complementary filter).
      MismatchState& ms = m.mis[i];
      const Mismatch& x = ms.m;
      const double sx = x.position_noise > 0.0 ? x.position_noise * gaussian(m.noise_rng) : 0.0;
      const double sy = x.position_noise > 0.0 ? x.position_noise * gaussian(m.noise_rng) : 0.0;
      const double sth = x.heading_noise > 0.0 ? x.heading_noise * gaussian(m.noise_rng) : 0.0;
      const double k = m.pose_filter;
      ms.ex = grid.wrap_coord(ms.ex + k * (delta(ms.ex, p.x) + sx));
      ms.ey = grid.wrap_coord(ms.ey + k * (delta(ms.ey, p.y) + sy));
      ms.eth += k * (b->GetAngle() + sth - ms.eth);
      t.ax = tracking_accel(delta(ms.ex, prev.x), t.rx, nx, vel.x, dt, g.pos_gain, g.vel_gain, a_lim);
      t.ay = tracking_accel(delta(ms.ey, prev.y), t.ry, ny, vel.y, dt, g.pos_gain, g.vel_gain, a_lim);
      t.alpha = tracking_accel(prev.theta - ms.eth, t.rth, nth, b->GetAngularVelocity(), dt, g.heading_gain,
                               g.heading_rate_gain, alpha_lim);
    } else {
      t.ax = tracking_accel(delta(p.x, prev.x), t.rx, nx, vel.x, dt, g.pos_gain, g.vel_gain, a_lim);
      t.ay = tracking_accel(delta(p.y, prev.y), t.ry, ny, vel.y, dt, g.pos_gain, g.vel_gain, a_lim);
      t.alpha = tracking_accel(prev.theta - b->GetAngle(), t.rth, nth, b->GetAngularVelocity(), dt, g.heading_gain,
                               g.heading_rate_gain, alpha_lim);
    }
    t.rx = nx;
    t.ry = ny;
    t.rth = nth;
    const bool ref_x = orient_of(t.ref.theta) == Orient::H;
    t.cx = (ref_x ? t.ref.v : 0.0) - nx;
    t.cy = (ref_x ? 0.0 : t.ref.v) - ny;
    t.cth = t.ref.omega - nth;
    peak = std::max(peak, std::max(std::abs(t.ax), std::abs(t.ay)) / lim.u_max);
    if (settled && m.sleep && m.stepped && b->GetContactList() == nullptr && std::abs(delta(p.x, prev.x)) <= kSleepPosTol && std::abs(delta(p.y, prev.y)) <= kSleepPosTol &&
        std::abs(prev.theta - b->GetAngle()) <= kSleepPosTol && std::abs(vel.x) <= kSleepVelTol &&
        std::abs(vel.y) <= kSleepVelTol && std::abs(b->GetAngularVelocity()) <= kSleepVelTol) {
      b->SetAwake(false);  // zeroes its velocity and forces; the reference's rates are 0 already (settled)
      if (!m.mis.empty()) std::fill(m.mis[i].pending.begin(), m.mis[i].pending.end(), 0.0f);  // nothing in flight
      continue;
    }
    ++awake_body_steps_;
    if (m.mis.empty()) {
      const double mass = b->GetMass();
      b->ApplyForceToCenter(b2Vec2(static_cast<float>(mass * t.ax), static_cast<float>(mass * t.ay)), false);
      b->ApplyTorque(static_cast<float>(b->GetInertia() * t.alpha), false);
      continue;
    }
    // Mismatch: the controller's nominal mass and inertia; the actuator clamps at force_limit_scale times the
    // controller's saturation; the command acts delay_steps steps later.
    MismatchState& ms = m.mis[i];
    const double f_lim = ms.m.force_limit_scale * ms.mass * a_lim;
    const double t_lim = ms.m.force_limit_scale * ms.inertia * alpha_lim;
    float cmd[3] = {static_cast<float>(std::clamp(ms.mass * t.ax, -f_lim, f_lim)),
                    static_cast<float>(std::clamp(ms.mass * t.ay, -f_lim, f_lim)),
                    static_cast<float>(std::clamp(ms.inertia * t.alpha, -t_lim, t_lim))};
    if (!ms.pending.empty()) {
      float* slot = ms.pending.data() + 3 * ms.head;
      for (int k = 0; k < 3; ++k) std::swap(cmd[k], slot[k]);  // apply the oldest, queue the newest
      ms.head = (ms.head + 1) % (ms.pending.size() / 3);
    }
    b->ApplyForceToCenter(b2Vec2(cmd[0], cmd[1]), false);
    b->ApplyTorque(cmd[2], false);
  }
  peak_force_ratio_ = peak;
  // 2. Contacts across the seam at the poses Box2D's collision pass is about to see (noted in step 1); then the step.
  seam.end_seam();
  const auto t0 = std::chrono::steady_clock::now();
  m.world->Step(static_cast<float>(dt), m.velocity_iterations, m.position_iterations);
  m.stepped = true;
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
    if (m.noise) {  // odometry: the estimate moves with the measured velocity (Box2D moved the body by vel*dt)
      MismatchState& ms = m.mis[i];
      ms.ex = grid.wrap_coord(ms.ex + vel.x * dt);
      ms.ey = grid.wrap_coord(ms.ey + vel.y * dt);
      ms.eth += b->GetAngularVelocity() * dt;
    }
    VehicleState& s = states[i];
    s.x = p.x;
    s.y = p.y;
    s.theta = b->GetAngle();
    // Box2D's velocity is the mean over the step (symplectic Euler). The speed reported for the end of the step
    // adds what the commanded profile adds within the step (its end-of-step minus its mean rate: a*dt/2 under
    // constant acceleration, exactly -mean when it comes to rest inside the step).
    const bool along_x = orient_of(s.theta) == Orient::H;
    s.v = deadband(along_x ? vel.x + t.cx : vel.y + t.cy);
    s.omega = deadband(b->GetAngularVelocity() + t.cth);
  }
}

long Box2dDynamics::contact_pairs() const { return impl_->world ? impl_->world->GetContactCount() : 0; }

void Box2dDynamics::hash_state(StateHasher& h) const {
  const Impl& m = *impl_;
  if (!m.world) return;
  h.add(static_cast<std::uint64_t>(m.bodies.size()));
  h.add(m.stepped);
  for (std::size_t i = 0; i < m.bodies.size(); ++i) {
    b2Body* b = m.bodies[i];
    const b2Vec2 p = b->GetPosition();
    const b2Vec2 vel = b->GetLinearVelocity();
    for (float f : {p.x, p.y, b->GetAngle(), vel.x, vel.y, b->GetAngularVelocity()}) h.add(f);
    h.add(b->IsAwake());
    const TrackState& t = m.track[i];
    for (double d : {t.ref.x, t.ref.y, t.ref.theta, t.ref.v, t.ref.omega, t.rx, t.ry, t.rth, t.ax, t.ay, t.alpha,
                     t.cx, t.cy, t.cth})
      h.add(d);
  }
  // Contacts in list order (the solver's order): flags, and the manifold whose point ids match the warm-start
  // impulses to the next step's points.
  for (b2Contact* c = m.world->GetContactList(); c; c = c->GetNext()) {
    h.add(c->GetFixtureA()->GetBody()->GetUserData().pointer);
    h.add(c->GetFixtureB()->GetBody()->GetUserData().pointer);
    h.add(c->IsTouching());
    h.add(c->IsEnabled());
    const b2Manifold* man = c->GetManifold();
    h.add(man->pointCount);
    if (man->pointCount == 0) continue;  // Box2D leaves the rest of an empty manifold unwritten (whatever memory held)
    h.add(man->type);
    for (float f : {man->localNormal.x, man->localNormal.y, man->localPoint.x, man->localPoint.y}) h.add(f);
    for (int k = 0; k < man->pointCount; ++k) {
      const b2ManifoldPoint& mp = man->points[k];
      for (float f : {mp.localPoint.x, mp.localPoint.y, mp.normalImpulse, mp.tangentImpulse}) h.add(f);
      h.add(mp.id.key);
    }
  }
  // The broad phase: each proxy's fat AABB (it moves only when the body leaves it, so it carries history, and pairs
  // are made and kept from it), in the tree's traversal order (which also depends on the tree's shape).
  struct ProxyWalk {
    const b2BroadPhase* bp;
    StateHasher* h;
    bool QueryCallback(std::int32_t id) {
      const b2AABB a = bp->GetFatAABB(id);
      const auto* proxy = static_cast<const b2FixtureProxy*>(bp->GetUserData(id));
      h->add(proxy->fixture->GetBody()->GetUserData().pointer);
      for (float f : {a.lowerBound.x, a.lowerBound.y, a.upperBound.x, a.upperBound.y}) h->add(f);
      return true;
    }
  };
  const b2BroadPhase& bp = m.world->GetContactManager().m_broadPhase;
  h.add(bp.GetProxyCount());
  h.add(bp.GetTreeHeight());
  b2AABB everything;
  everything.lowerBound.Set(-1e30f, -1e30f);
  everything.upperBound.Set(1e30f, 1e30f);
  ProxyWalk walk{&bp, &h};
  bp.Query(&walk, everything);
  m.contacts->hash_state(h);
  h.add(awake_body_steps_);
  h.add(peak_force_ratio_);
  if (!m.mis.empty()) {  // only with mismatch, so nominal runs keep their hash
    h.add(m.noise_rng.state());
    for (const MismatchState& ms : m.mis) {
      h.add(static_cast<std::uint64_t>(ms.head));
      for (float f : ms.pending) h.add(f);
      if (m.noise) {
        h.add(ms.ex);
        h.add(ms.ey);
        h.add(ms.eth);
      }
    }
  }
}

void Box2dDynamics::set_body_velocity_for_test(int i, double vx, double vy, double omega) {
  b2Body* b = impl_->bodies.at(static_cast<std::size_t>(i));
  b->SetLinearVelocity(b2Vec2(static_cast<float>(vx), static_cast<float>(vy)));
  b->SetAngularVelocity(static_cast<float>(omega));
}

long Box2dDynamics::vehicle_contacts() const { return impl_->contacts ? impl_->contacts->contacts() : 0; }

long Box2dDynamics::obstacle_contacts() const { return impl_->contacts ? impl_->contacts->obstacle_contacts() : 0; }

}  // namespace hw
