#include "model/integrator_params.h"

#include "common/validate.h"

namespace quadcert::model {

IntegratorKind parse_integrator_kind(std::string_view s, std::string_view field) {
  if (s == "dopri5") return IntegratorKind::kDopri5;
  if (s == "rk4") return IntegratorKind::kRk4;
  throw InputError(std::string(field), std::string(s), "must be one of dopri5, rk4");
}

std::string_view to_string(IntegratorKind k) {
  return k == IntegratorKind::kDopri5 ? "dopri5" : "rk4";
}

Problems IntegratorParams::validate(std::string_view prefix) const {
  Problems out;
  check_range(out, join_field(prefix, "rtol"), rtol, 1e-14, 1e-1);
  check_range(out, join_field(prefix, "atol"), atol, 1e-16, 1e-1);
  check_range(out, join_field(prefix, "dt"), dt, 1e-9, 1.0);
  check_range(out, join_field(prefix, "max_step"), max_step, 0.0, 1e3);
  if (max_steps < 1 || max_steps > 2'000'000'000L)
    out.push_back({join_field(prefix, "max_steps"), std::to_string(max_steps), "must lie in [1, 2e9]"});
  return out;
}

}  // namespace quadcert::model
