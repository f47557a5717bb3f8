# Rogue vehicle (faults.rogue, docs/reliability.md): vehicle 3 loses its brakes at t = 20 s. It decelerates at a
# quarter of u-bar at most, so it overruns the cell it brakes into (its reservation), by 1.5 cells from cruise.
# The hub's guarantee does not cover a vehicle that breaks the protocol: the safety monitor reports I2/I3
# violations, and with Box2D the contacts that follow. `highways run --strict` on this file exits 3.
grid: {size: 12, wrap: true}
vehicles: {count: 36}
dynamics: box2d
planner: {name: aha}
seed: 3
duration: 40
faults:
  rogue: [{vehicle: 3, at: 20, kind: no_brakes, brake_fraction: 0.25}]
