# robust_20x20.yaml's mismatch and robust settings on the 33x46 Kiva floor (scenarios/warehouse/kiva_33x46.yaml)
# with 200 vehicles: mass 1-2x, delay 2 steps, noise 0.01; u_max/2, alpha_max/2, force_margin 1.5, kp 100, kd 20.
map:
  warehouse: {shelf_rows: 8, blocks: 3, block_length: 10, home_pairs: 2}
missions: {targets: endpoints, starts: free}
vehicles: {count: 200}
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
planner: {name: aha}
monitor: {margin: true}
seed: 1
duration: 300
