// Gains of the NDI/FACM/FDOACM family, eqs. (12)–(16), and of the FDO (30)–(31).
// All gain "matrices" are diagonal (MODEL.md §1); each Vec3d holds the diagonal [p, q, r].
#pragma once

#include <string>
#include <string_view>

#include "common/errors.h"
#include "model/math.h"

namespace quadcert::controllers {

/// Which sign multiplies |λ|^α in the auxiliary system (12)–(13) (MODEL.md §3, [choice]).
enum class AuxSign {
  kError,  ///< |λ|^α ∘ sign(e), as printed (Definition 1 applied to (λ, e))
  kSelf,   ///< sig^α(λ), the usual form
};
AuxSign parse_aux_sign(std::string_view s, std::string_view field);
std::string_view to_string(AuxSign s);

/// Gains of (12)–(16). Defaults: the paper's Section 4.
struct FacmGains {
  Vec3d C1{3.75, 3.75, 3.75};  ///< c1 of (14), 1/s
  Vec3d C2{1, 1, 1};           ///< c2 of (14), rad^(1−α)/s
  Vec3d C3{15, 15, 15};        ///< c3 of (16), 1/s
  Vec3d C4{1, 1, 1};           ///< c4 of (16), rad^(1−α)·s^(α−2)
  Vec3d K1{5, 5, 5};           ///< k1 of (12), 1/s
  Vec3d K2{1, 1, 1};           ///< k2 of (12), rad^(1−α)/s
  Vec3d K3{2, 2, 2};           ///< k3 of (13), 1/s
  Vec3d K4{0.1, 0.1, 0.1};     ///< k4 of (13), rad^(1−α)·s^(α−2)
  Vec3d b1{0.05, 0.05, 0.05};  ///< b1 of (12), coupling λ2 -> λ̇1, 1
  int m = 99;                  ///< numerator of α = m/n (positive odd, m < n)
  int n = 103;                 ///< denominator of α = m/n (positive odd)
  AuxSign aux_sign = AuxSign::kError;  ///< sign convention of (12)–(13)
  /// Guard ε of the analytic ẋ2d: d/de|e|^α is evaluated at max(|e|, ε), rad.
  double guard_eps = 1e-9;

  /// α = m/n.
  double alpha() const { return static_cast<double>(m) / static_cast<double>(n); }
  Problems validate(std::string_view prefix = "controller") const;
};

/// Optional second-order command filter for x2d (MODEL.md §4, [choice], off by default):
///   \ddot x_{2d,f} = ω² (x_{2d} − x_{2d,f}) − 2ζω \dot x_{2d,f}
/// used in place of the analytic x2d, ẋ2d.
struct CommandFilterParams {
  bool enabled = false;  ///< off: the analytic ẋ2d (the paper's law)
  double omega = 100.0;  ///< natural frequency ω, rad/s
  double zeta = 0.9;     ///< damping ratio ζ, 1
  Problems validate(std::string_view prefix = "controller.command_filter") const;
};

}  // namespace quadcert::controllers
