max_range_m: [1
