# Mean mission time of AHA without faults (fig12_mission_time_sweep.yaml: 1000 s, averaged over
# [200 s, 1000 s], seeds 101..103): vehicles x window / missions; mean, 95 % CI, n.
40: {faults: {inactive_every: {duration: 14.99}}}  # 14.99 +- 0.53 s, n = 3
80: {faults: {inactive_every: {duration: 19.01}}}  # 19.01 +- 0.21 s, n = 3
120: {faults: {inactive_every: {duration: 27.80}}}  # 27.80 +- 5.59 s, n = 3
160: {faults: {inactive_every: {duration: 38.62}}}  # 38.62 +- 0.35 s, n = 3
200: {faults: {inactive_every: {duration: 64.73}}}  # 64.73 +- 1.77 s, n = 3
