name: r
max_v_mps: fast
