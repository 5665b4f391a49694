#include "controllers/ccfntsm.h"

#include "common/validate.h"

namespace quadcert::controllers {

Problems CcfntsmParams::validate(std::string_view prefix) const {
  Problems out;
  check_positive(out, join_field(prefix, "beta1"), beta1);
  check_positive(out, join_field(prefix, "beta2"), beta2);
  check_positive(out, join_field(prefix, "k1"), k1);
  check_positive(out, join_field(prefix, "k2"), k2);
  check_positive(out, join_field(prefix, "L"), L);
  for (int j = 0; j < 3; ++j) {
    const std::string g2 = index_field(join_field(prefix, "gamma2"), j);
    const std::string g1 = index_field(join_field(prefix, "gamma1"), j);
    if (!(gamma2[j] > 1.0 && gamma2[j] < 2.0)) out.push_back({g2, format_value(gamma2[j]), "must lie in (1, 2)"});
    if (!(gamma1[j] > gamma2[j]) || !std::isfinite(gamma1[j]))
      out.push_back({g1, format_value(gamma1[j]), "must be > gamma2 = " + format_value(gamma2[j])});
  }
  if (!(rho > 0.0 && rho < 1.0)) out.push_back({join_field(prefix, "rho"), format_value(rho), "must lie in (0, 1)"});
  check_positive(out, join_field(prefix, "l1"), l1);
  check_positive(out, join_field(prefix, "l2"), l2);
  return out;
}

}  // namespace quadcert::controllers
