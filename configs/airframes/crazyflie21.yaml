# Bitcraze Crazyflie 2.1 (brushed 7x16 mm motors, 45 mm props), quad-X.
# Sources:
#   arm length, thrust-to-torque ratio, PWM-to-thrust curve: bitcraze/crazyflie-firmware,
#     src/modules/src/power_distribution_quadrotor.c (armLength = 0.046 m,
#     thrustToTorque = 0.005964552 m, thrust = 0.091492681 pwm^2 + 0.067673604 pwm N, pwm in [0, 1],
#     after Förster, "System Identification of the Crazyflie 2.0 Nano Quadrocopter", ETH Zürich, 2015).
#   T_max = the curve at pwm = 1 = 0.159166285 N per rotor; T_min = 0 (motors may stop).
#   mass 27 g: Bitcraze's Crazyflie 2.1 product datasheet.
# The paper's u_max = 0.5 N·m belongs to a ~1 kg frame (J = 4e-3 kg·m²); this airframe produces
# at most 8.6e-3 N·m of roll torque at hover (box scale 0.0023 against 0.5 N·m), so the paper's box
# is not producible by it (tests/analysis/attainable_moments_test.cc).
motors:
  mixer: quad_x
  arm_length: 0.046          # m, centre to rotor axis
  yaw_coefficient: 0.005964552   # m, yaw reaction torque per newton of thrust
  thrust_min: 0.0            # N per rotor
  thrust_max: 0.159166285    # N per rotor
  mass: 0.027                # kg (hover collective m g)
  gravity: 9.81              # m/s²
  source: "bitcraze/crazyflie-firmware power_distribution_quadrotor.c; Crazyflie 2.1 datasheet (27 g)"
