vehicles: {count: 3}
