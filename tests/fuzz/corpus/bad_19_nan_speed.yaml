grid: {size: 10}
vehicles: {count: 3}
limits: {v_max: .nan}
