# Per density: one mean mission time (fig12_mission_time_sweep.yaml) and the CA (tau, c_max) tuned
# under silent faults (fig12_ca_tune_sweep.yaml, assets/results/fig12/ca_tune.md).
40: {faults: {inactive_every: {duration: 14.99}}, planner: {aha: {congestion: {tau: 5, c_max: 2}}}}
80: {faults: {inactive_every: {duration: 19.01}}, planner: {aha: {congestion: {tau: 5, c_max: 4}}}}
120: {faults: {inactive_every: {duration: 27.80}}, planner: {aha: {congestion: {tau: 2, c_max: 4}}}}
160: {faults: {inactive_every: {duration: 38.62}}, planner: {aha: {congestion: {tau: 10, c_max: 0.5}}}}
200: {faults: {inactive_every: {duration: 64.73}}, planner: {aha: {congestion: {tau: 2, c_max: 0.5}}}}
