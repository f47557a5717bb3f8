# Mean mission time of AHA without faults (fig12_mission_time_sweep.yaml: 1000 s, averaged over
# [200 s, 1000 s], seeds 101..103): vehicles x window / missions; mean, 95 % CI, n.
40: {faults: {inactive_every: {duration: 14.94}}}  # 14.94 +- 0.12 s, n = 3
80: {faults: {inactive_every: {duration: 18.57}}}  # 18.57 +- 0.22 s, n = 3
120: {faults: {inactive_every: {duration: 24.99}}}  # 24.99 +- 0.27 s, n = 3
160: {faults: {inactive_every: {duration: 37.35}}}  # 37.35 +- 1.11 s, n = 3
200: {faults: {inactive_every: {duration: 62.02}}}  # 62.02 +- 1.59 s, n = 3
