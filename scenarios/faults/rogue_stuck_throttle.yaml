# Rogue vehicle (faults.rogue, docs/reliability.md): vehicle 3's throttle sticks at t = 20 s. Full acceleration
# the way it is going, up to v-bar, and it never brakes or turns again (on this torus it laps its row or column).
# The hub's guarantee does not cover a vehicle that breaks the protocol: the safety monitor reports I2/I3
# violations, and with Box2D the contacts that follow. `highways run --strict` on this file exits 3.
grid: {size: 12, wrap: true}
vehicles: {count: 36}
dynamics: box2d
planner: {name: aha}
seed: 3
duration: 40
faults:
  rogue: [{vehicle: 3, at: 20, kind: stuck_throttle}]
