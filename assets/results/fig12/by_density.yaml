# Per density: one mean mission time (fig12_mission_time_sweep.yaml) and the CA (tau, c_max) tuned
# under silent faults (fig12_ca_tune_sweep.yaml, assets/results/fig12/ca_tune.md).
40: {faults: {inactive_every: {duration: 14.94}}, planner: {aha: {congestion: {tau: 2, c_max: 2}}}}
80: {faults: {inactive_every: {duration: 18.57}}, planner: {aha: {congestion: {tau: 2, c_max: 2}}}}
120: {faults: {inactive_every: {duration: 24.99}}, planner: {aha: {congestion: {tau: 2, c_max: 1}}}}
160: {faults: {inactive_every: {duration: 37.35}}, planner: {aha: {congestion: {tau: 5, c_max: 0.5}}}}
