grid:
	size: 10
vehicles: {count: 3}
