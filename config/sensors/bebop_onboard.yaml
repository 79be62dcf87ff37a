# Sensor profile "bebop_onboard": what the Bebop 2's flight computer measures in seed 001 section VIII.C,
# where "the sampling rate of the motion capturing system was reduced from 120 Hz to 10 Hz ... Only
# position measurements were transmitted to the onboard flight controller", and attitude came from a
# complementary filter of the IMU and the magnetometer (select it with controller.estimator.type:
# complementary). IMU and rotor speeds at 512 Hz (seed 001 VII: "The inertial measurement unit (IMU)
# measured the angular rates ... and the specific force ... at 512 Hz"; the motor controllers "measured
# the rotor rotational rates in RPM at 512 Hz", so in whole RPM). The seed gives no noise figures: the
# values below are ours, typical of the MEMS IMUs of small quadrotors (gyroscope 0.005 deg/s/sqrt(Hz),
# accelerometer 400 micro-g/sqrt(Hz), integrated over the 256 Hz Nyquist band of a 512 Hz sampling),
# and a magnetometer heading of 2 deg standard deviation at 100 Hz.
X: {sample_rate_hz: 10}   # seed 001 VIII.C: position at 10 Hz (GPS-like)
Y: {sample_rate_hz: 10}   # seed 001 VIII.C: position at 10 Hz (GPS-like)
Z: {sample_rate_hz: 10}   # seed 001 VIII.C: position at 10 Hz (GPS-like)
p: {sample_rate_hz: 512, noise_variance: 1.9e-6}   # (rad/s)^2: sigma = 0.005 deg/s/sqrt(Hz) * sqrt(256 Hz) = 1.4e-3 rad/s
q: {sample_rate_hz: 512, noise_variance: 1.9e-6}   # as p
r: {sample_rate_hz: 512, noise_variance: 1.9e-6}   # as p
Ax: {sample_rate_hz: 512, noise_variance: 3.9e-3}  # (m/s^2)^2: sigma = 400e-6 * 9.81 m/s^2/sqrt(Hz) * sqrt(256 Hz) = 0.063 m/s^2
Ay: {sample_rate_hz: 512, noise_variance: 3.9e-3}  # as Ax
Az: {sample_rate_hz: 512, noise_variance: 3.9e-3}  # as Ax
psi: {sample_rate_hz: 100, noise_variance: 1.2e-3} # rad^2: magnetometer heading, sigma = 2 deg
omega1: {sample_rate_hz: 512, quantum: 0.10471975511965977}   # rad/s: whole RPM (2 pi / 60) at 512 Hz
omega2: {sample_rate_hz: 512, quantum: 0.10471975511965977}   # as omega1
omega3: {sample_rate_hz: 512, quantum: 0.10471975511965977}   # as omega1
omega4: {sample_rate_hz: 512, quantum: 0.10471975511965977}   # as omega1
