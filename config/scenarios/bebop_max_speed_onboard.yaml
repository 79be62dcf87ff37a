# Seed 001 section VIII.C: the maximum-speed test of bebop_max_speed.yaml flown with imperfect state
# estimates, "INDI with 10 Hz position and its own attitude estimate": positions at 10 Hz, IMU and rotor
# speeds at 512 Hz with noise (sensor profile bebop_onboard), attitude from the on-board complementary
# filter and velocity from the accelerometer-aided position observer (controller.estimator). The seed's
# vehicle still flew at 8.4 m/s in this setting.
include:
  - bebop_max_speed.yaml
name: bebop_max_speed_onboard
description: seed 001 VIII.C, maximum-speed test with 10 Hz position and on-board attitude estimation
sensors:
  profile: bebop_onboard
controller:
  estimator: {type: complementary}
