# The soak of `make soak`: one hour simulated at density 0.5 on a 20x20 torus, Box2D bodies, AHA, with
# injected failures (random temporary and a few permanent ones), a late hub and lost messages.
grid: {size: 20}
vehicles: {count: 200}
dynamics: box2d
# replan_after 1 s: with AHA's default of 3 s a fault-free fleet at density 0.5 slowly gridlocks over half an
# hour (missions per minute fall from ~200 to ~15); re-planning after 1 s keeps ~230 per minute (ideal dynamics).
planner: {name: aha, replan_after: 1}
faults:
  random_failures: {rate: 0.002, duration: 20}
  failures:
    - {vehicle: 5, at: 600, duration: .inf}
    - {vehicle: 77, at: 1800, duration: .inf}
  hub_delay_rounds: 1
  lost_grant: 0.05
  lost_release: 0.05
monitor: {stall_after: 60, timeline_period: 60}
seed: 11
duration: 3600
