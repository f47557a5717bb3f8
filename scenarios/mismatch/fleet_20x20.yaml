# Issue 17 item 4: the default 20x20 torus, 100 vehicles, on Box2D bodies that are not the controller's model:
# mass 1-2x the nominal (a drive unit with or without a pod, one draw per vehicle), commands 2 physics steps
# (20 ms) late, the pose read with 0.01 cell / 0.01 rad noise. Default gains and force_margin: outside the
# envelope (delay 2 destabilises the nominal-mass vehicles), see docs/dynamics.md. robust_20x20.yaml is the fix.
grid: {size: 20, wrap: true}
vehicles: {count: 100}
dynamics: box2d
physics:
  mass_scale: {spread: [1, 2]}
  delay_steps: 2
  position_noise: 0.01
  heading_noise: 0.01
planner:
  name: aha
  aha: {delta_h: 16, delta_s: 6, delta_block: 6, delta_0: 0.5, time_tol: 1.0, replan_after: 2}
monitor: {margin: true}
seed: 1
duration: 300
