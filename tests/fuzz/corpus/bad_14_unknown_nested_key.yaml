grid: {size: 10}
vehicles: {count: 3}
limits: {vmax: 1}
