grid: {size: 10}
vehicles: {count: 3}
faults: {visibility: hidden}
