max_range: 3
