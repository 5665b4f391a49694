#include "configs/starter.h"

#include "common/errors.h"

namespace quadcert::config {
namespace {

struct Airframe {
  std::string name, title, plant, disturbance, motors;
};

std::vector<Airframe> airframes() {
  return {
      {"paper", "the paper's quadrotor (Zhang, Li, Zhang 2024, Section 4)",
       "  J: [0.004021, 0.004021, 0.006564]   # inertia diag(Jx, Jy, Jz), kg·m² (Section 4)\n"
       "  u_max: [0.5, 0.5, 0.5]              # torque limits u_j,max of (9), N·m (Scenario 2)\n",
       "  kind: table1                        # Table 1 of the paper (rad/s²)\n"
       "  units: acceleration                 # values in rad/s² (torque: N·m, converted with J⁻¹)\n"
       "  table1_sign: -1                     # the lost operator in d_p, d_r (MODEL.md §7)\n",
       ""},
      {"crazyflie21", "Bitcraze Crazyflie 2.1 (27 g, 92 mm quad-X)",
       "  # J: Förster, \"System Identification of the Crazyflie 2.0 Nano Quadrocopter\", ETH Zürich 2015\n"
       "  J: [1.395e-5, 1.436e-5, 2.173e-5]   # kg·m²\n"
       "  # u_max at hover from configs/airframes/crazyflie21.yaml: roll/pitch (L/√2)·m g =\n"
       "  # 0.046/√2 · 0.265 N = 8.6e-3 N·m; yaw c·m g = 0.005965 m · 0.265 N = 1.58e-3 N·m\n"
       "  u_max: [0.0086, 0.0086, 0.0015]     # N·m\n",
       "  kind: constant                      # a steady wind torque\n"
       "  units: torque                       # values in N·m (converted to rad/s² with J⁻¹ at load)\n"
       "  constant: [2.0e-4, 2.0e-4, 0.0]     # N·m (2.3 % of the roll authority)\n",
       "motors:                               # rotor layout (configs/airframes/crazyflie21.yaml)\n"
       "  mixer: quad_x\n"
       "  arm_length: 0.046                   # m\n"
       "  yaw_coefficient: 0.005964552        # m\n"
       "  thrust_min: 0.0                     # N per rotor\n"
       "  thrust_max: 0.159166285             # N per rotor\n"
       "  mass: 0.027                         # kg\n"
       "  gravity: 9.81                       # m/s²\n"
       "  source: \"bitcraze/crazyflie-firmware power_distribution_quadrotor.c; Crazyflie 2.1 datasheet (27 g)\"\n"},
  };
}

}  // namespace

std::vector<std::string> starter_airframes() {
  std::vector<std::string> out;
  for (const Airframe& a : airframes()) out.push_back(a.name);
  return out;
}

std::string starter_config(const std::string& airframe) {
  for (const Airframe& a : airframes()) {
    if (a.name != airframe) continue;
    return "# Starter parameter file written by `quadcert init --airframe " + a.name + "`: " + a.title + ".\n"
           "# Every key is described in docs/CONFIG.md. Check it with `quadcert check FILE`.\n"
           "# Units: rad, rad/s, N·m, kg·m², s; disturbances in rad/s² unless disturbance.units: torque.\n"
           "name: my_" + a.name + "\n"
           "title: \"NDI + FDO + anti-saturation on " + a.title + "\"\n\n"
           "plant:\n" + a.plant +
           "\nreference:                            # desired attitude [φd, θd, ψd] (the paper's, Section 4)\n"
           "  channels:\n"
           "    - {kind: sinusoid, amplitude: 0.32, omega: 1.3, phase: 1.5707963267948966, offset: 0.3}\n"
           "    - {kind: sinusoid, amplitude: 0.32, omega: 1.3, phase: 0.0, offset: 0.5}\n"
           "    - {kind: constant, offset: 0.0}\n"
           "    # other kinds: {kind: smooth_step, from: 0, to: 0.3, start: 1, duration: 0.5}\n\n"
           "disturbance:                          # d(t) of (2); other kinds: zero, knots, sines\n" + a.disturbance +
           "\ncontroller:                           # gains of (12)–(16), diagonal [p, q, r] (the paper's)\n"
           "  C1: [3.75, 3.75, 3.75]\n"
           "  C2: [1, 1, 1]\n"
           "  C3: [15, 15, 15]\n"
           "  C4: [1, 1, 1]\n"
           "  K1: [5, 5, 5]\n"
           "  K2: [1, 1, 1]\n"
           "  K3: [2, 2, 2]\n"
           "  K4: [0.1, 0.1, 0.1]\n"
           "  b1: [0.05, 0.05, 0.05]\n"
           "  m: 99                               # α = m/n (odd m < n)\n"
           "  n: 103\n\n"
           "observer:                             # FDO (30)–(31)\n"
           "  A1: [100, 100, 100]\n"
           "  A2: [300, 300, 300]\n"
           "  k: [100, 100, 100]\n\n"
           "initial:\n"
           "  x1: [0.0, 0.0, 0.3]                 # Θ(0), rad\n"
           "  x2: [0.0, 0.0, 0.0]                 # Ω(0), rad/s\n\n"
           "simulation:                           # numerical settings (defaults in docs/CONFIG.md)\n"
           "  horizon: 10.0                       # s\n"
           "  output_dt: 0.001                    # s\n"
           "  integrator: {kind: dopri5, rtol: 1.0e-8, atol: 1.0e-10, dt: 1.0e-4, max_step: 0.01}\n\n"
           "runs:\n"
           "  - {controller: fdoacm, dhat: observer, label: \"FDOACM\"}\n"
           "  - {controller: facm, dhat: zero, label: \"FACM (no observer)\"}\n" +
           (a.motors.empty() ? "" : "\n" + a.motors);
  }
  std::string names;
  for (const Airframe& a : airframes()) names += (names.empty() ? "" : ", ") + a.name;
  throw InputError("--airframe", airframe, "is not a known airframe (known: " + names + ")");
}

}  // namespace quadcert::config
