// The rotors of the airframe (analysis/attainable_moments.h): the `motors:` section of a parameter
// file. Data only, so that the config layer can carry them.
#pragma once

#include <string>
#include <string_view>

#include "common/errors.h"

namespace quadcert::analysis {

/// The rotors of the airframe (a `motors:` section).
struct MotorsParams {
  std::string mixer = "quad_x";       ///< "quad_x" | "quad_plus"
  double arm_length = 0.046;          ///< l: centre to rotor axis, m
  double yaw_coefficient = 0.005964552;  ///< c_τ: yaw reaction torque per thrust, m
  double thrust_min = 0.0;            ///< T_min per rotor, N
  double thrust_max = 0.159166285;    ///< T_max per rotor, N
  double mass = 0.027;                ///< m, for the hover collective m g, kg
  double gravity = 9.81;              ///< g, m/s²
  std::string source;                 ///< where the numbers come from (free text)
  /// Every problem: unknown mixer, l <= 0, c_τ < 0, T_min < 0, T_min > T_max, m <= 0, and a hover
  /// thrust outside [4 T_min, 4 T_max].
  Problems validate(std::string_view prefix = "motors") const;
};
/// The defaults: Crazyflie 2.x (bitcraze/crazyflie-firmware, src/modules/src/
/// power_distribution_quadrotor.c: armLength 0.046 m, thrustToTorque 0.005964552 m,
/// thrust(pwm) = 0.091492681 pwm² + 0.067673604 pwm N with pwm in [0, 1], so T_max = 0.159166 N;
/// mass 27 g, Bitcraze's Crazyflie 2.1 datasheet). configs/airframes/crazyflie21.yaml ships them.

}  // namespace quadcert::analysis
