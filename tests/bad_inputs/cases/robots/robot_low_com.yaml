# The robot of the paper's MPPI experiments on the three maps (authors' runner and configs): a
# kinematic unicycle evaluated on the terrain through a disk footprint of radius 0.3 m,
# |v| <= 0.5 m/s, |w| <= 1.3 rad/s. The authors give no chassis; the box below is the paper's
# simulated robot's (scenarios/robots/sim_robot.yaml explains it); it only matters for the
# chassis-collision and tip-over checks.
name: robot_low_com
footprint_radius_m: 0.3
length_m: 0.20
width_m: 0.22
height_m: 0.10
wheel_base_m: 0.11
track_width_m: 0.20
clearance_m: 0.02
com_height_m: 0.02
max_v_mps: 0.5
min_v_mps: -0.5
max_w_radps: 1.3
# Acceleration limits of the authors' MPPI configs (max_v_acc, max_w_acc).
max_v_acc_mps2: 1.0
max_w_acc_radps2: 2.0
# Critical slope and roughness of the authors' configs (slope_crit, roughness_crit).
max_slope_rad: 0.2
max_roughness_m: 0.01
