#include "controllers/gains.h"

#include "common/validate.h"

namespace quadcert::controllers {

AuxSign parse_aux_sign(std::string_view s, std::string_view field) {
  if (s == "error") return AuxSign::kError;
  if (s == "self") return AuxSign::kSelf;
  throw InputError(std::string(field), std::string(s), "must be one of error, self");
}

std::string_view to_string(AuxSign s) { return s == AuxSign::kError ? "error" : "self"; }

Problems FacmGains::validate(std::string_view prefix) const {
  Problems out;
  const char* names[] = {"C1", "C2", "C3", "C4", "K1", "K2", "K3", "K4", "b1"};
  const Vec3d* vals[] = {&C1, &C2, &C3, &C4, &K1, &K2, &K3, &K4, &b1};
  for (int i = 0; i < 9; ++i) check_positive(out, join_field(prefix, names[i]), *vals[i]);
  auto odd_positive = [&](const char* f, int v) {
    if (v <= 0 || v % 2 == 0)
      out.push_back({join_field(prefix, f), std::to_string(v), "must be a positive odd integer"});
  };
  odd_positive("m", m);
  odd_positive("n", n);
  if (m >= n) out.push_back({join_field(prefix, "m"), std::to_string(m), "must be < n = " + std::to_string(n) + " (alpha = m/n < 1)"});
  check_range(out, join_field(prefix, "guard_eps"), guard_eps, 1e-15, 1e-3);
  return out;
}

Problems CommandFilterParams::validate(std::string_view prefix) const {
  Problems out;
  check_range(out, join_field(prefix, "omega"), omega, 1e-3, 1e5);
  check_range(out, join_field(prefix, "zeta"), zeta, 1e-3, 100.0);
  return out;
}

}  // namespace quadcert::controllers
