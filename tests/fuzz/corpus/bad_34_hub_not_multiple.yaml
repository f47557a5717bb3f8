grid: {size: 10}
vehicles: {count: 3}
hub: {period: 0.015}
