max_range_m: 3
max_range_m: 4
