max_range_m: .nan
