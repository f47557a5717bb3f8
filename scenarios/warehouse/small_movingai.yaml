# A small MovingAI map (small_movingai.map): walls '@' and trees 'T' are obstacles; random free-cell targets.
map: {file: small_movingai.map}
vehicles: {count: 12}
planner: {name: whca}
seed: 2
duration: 100
