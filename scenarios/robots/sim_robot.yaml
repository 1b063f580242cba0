# The paper's simulated four-wheel differential-drive robot ("Experiments in Simulation"):
# wheel base 11 cm, length 20 cm, width 22 cm, clearance 2 cm, at most 0.5 m/s and 1.3 rad/s.
# Numbers the paper leaves open, chosen here:
#  - footprint radius 0.2 m: a disk just enclosing the 0.20 x 0.22 m chassis (half diagonal
#    0.149 m) with a margin, used for the plane fits of the terrain analysis;
#  - chassis height 0.10 m, centre of mass at the middle of the box, 0.02 + 0.05 = 0.07 m above
#    the support plane: the static tip-over angle over the front or rear axle is
#    atan((0.11 / 2) / 0.07) = 0.67 rad, sideways atan((0.18 / 2) / 0.07) = 0.91 rad. The 0.59 rad
#    ramp leaves only 0.08 rad of static margin, so braking or turning on it can tip the robot, as
#    the paper reports;
#  - track width 0.18 m: wheel centres inside the 0.22 m wide body (wheels about 4 cm wide);
#  - critical slope and roughness as in the authors' MPPI configs.
name: sim_robot
footprint_radius_m: 0.2
length_m: 0.20
width_m: 0.22
height_m: 0.10
wheel_base_m: 0.11
track_width_m: 0.18
clearance_m: 0.02
com_height_m: 0.07
max_v_mps: 0.5
min_v_mps: -0.5
max_w_radps: 1.3
# Acceleration limits of the authors' MPPI configs (max_v_acc, max_w_acc).
max_v_acc_mps2: 1.0
max_w_acc_radps2: 2.0
max_slope_rad: 0.2
max_roughness_m: 0.01
