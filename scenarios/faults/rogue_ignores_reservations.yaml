# Rogue vehicle (faults.rogue, docs/reliability.md): vehicle 3 stops waiting for grants at t = 20 s. It drives
# every leg of its plan to the break point at once, into cells the hub has not granted it (or has granted to others).
# The hub's guarantee does not cover a vehicle that breaks the protocol: the safety monitor reports I2/I3
# violations, and with Box2D the contacts that follow. `highways run --strict` on this file exits 3.
grid: {size: 12, wrap: true}
vehicles: {count: 36}
dynamics: box2d
planner: {name: aha}
seed: 3
duration: 40
faults:
  rogue: [{vehicle: 3, at: 20, kind: ignores_reservations}]
