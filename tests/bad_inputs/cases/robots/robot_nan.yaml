name: r
footprint_radius_m: .nan
