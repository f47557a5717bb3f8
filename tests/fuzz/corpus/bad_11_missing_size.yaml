grid: {wrap: true}
vehicles: {count: 3}
