# fleet_20x20.yaml with the controller made robust to the mismatch it carries (docs/dynamics.md, "Robust
# settings"): plan and track with half the acceleration (u_max/2, alpha_max/2: the heaviest body, 2x, can follow
# with 25 % left for feedback), keep the actuator's force (force_margin 1.5: m*0.5*(1+1.5) = 1.25 m, as before),
# and a quarter of the default gains' bandwidth squared (kp 100, kd 20: stable with a 2-step delay at mass 1-3).
# The reservation look-ahead follows from u_max: v^2/(2*0.5) + 2*h*v + 1/2 = 1.7 cells (nominal 1.2).
grid: {size: 20, wrap: true}
vehicles: {count: 100}
dynamics: box2d
limits: {u_max: 0.5, alpha_max: 3.141592653589793}
physics:
  mass_scale: {spread: [1, 2]}
  delay_steps: 2
  position_noise: 0.01
  heading_noise: 0.01
  pos_gain: 100
  vel_gain: 20
  heading_gain: 100
  heading_rate_gain: 20
  force_margin: 1.5
planner:
  name: aha
  aha: {delta_h: 16, delta_s: 6, delta_block: 6, delta_0: 0.5, time_tol: 1.0, replan_after: 2}
monitor: {margin: true}
seed: 1
duration: 300
