grid: {size: 10}
vehicles: {count: 3, footprint: {length: 0.9, width: 0.5}}
