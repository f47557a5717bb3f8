grid: {size: 10}
vehicles: {count: 3}
dynamics: mujoco
