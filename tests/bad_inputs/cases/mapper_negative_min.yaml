min_range_m: -1
