name: r
footprint_radius_m: -1
