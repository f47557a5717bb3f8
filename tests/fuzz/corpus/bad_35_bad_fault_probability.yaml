grid: {size: 10}
vehicles: {count: 3}
faults: {lost_grant: 1.5}
