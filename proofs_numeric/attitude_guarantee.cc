#include "reports/attitude_guarantee.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>

namespace quadcert::reports {

AttitudeGuarantee attitude_guarantee(const std::vector<proofs::Check>& checks, double lambda1_bound, double band) {
  AttitudeGuarantee g;
  g.theorem1 = std::numeric_limits<double>::quiet_NaN();
  g.band = band;
  double v_res = std::numeric_limits<double>::quiet_NaN();
  for (const proofs::Check& c : checks) {
    if (c.id == "T1s.residual" && c.evidence != "not_applicable" && std::isfinite(c.value) && c.value >= 0) {
      v_res = c.value;
      g.theorem1 = std::sqrt(2 * c.value) + lambda1_bound;
      g.theorem1_evidence = c.evidence;
    }
    if (c.id == "R.peak_error") {
      // the value is the tube's bound whenever the tube was completed — also when an attack
      // refuted the row's band (the band was too tight, the bound still holds); not_applicable:
      // the tube stopped, it bounds nothing
      const bool bound = (c.evidence == "proved" || c.evidence == "refuted") && std::isfinite(c.value);
      g.tube.push_back(bound ? c.value : std::numeric_limits<double>::quiet_NaN());
      g.tube_evidence = "proved";
      if (const auto at = c.note.find("after t = "); at != std::string::npos && g.tube_after.empty()) {
        const auto end = c.note.find(',', at);
        g.tube_after = c.note.substr(at + 6, end == std::string::npos ? std::string::npos : end - at - 6);
      }
    }
  }
  if (std::isfinite(g.theorem1)) {
    g.text = fmt::format("guaranteed attitude error: |x1 − x1d| <= {:.3g} rad per channel eventually (Theorem 1, sound "
                         "form: |(e1, e2)| <= {:.3g} from V_res = {:.4g}, plus |λ1| <= {:.3g}; {}), {:.3g}× the settle "
                         "band {:.3g} rad",
                         g.theorem1, std::sqrt(2 * v_res), v_res, lambda1_bound, g.theorem1_evidence, g.theorem1 / band, band);
  } else {
    g.text = "guaranteed attitude error: none from Theorem 1 (T1s.residual is not applicable)";
  }
  bool tube_all = g.tube.size() == 3;
  for (double v : g.tube) tube_all = tube_all && std::isfinite(v);
  if (tube_all)
    g.text += fmt::format("; |x1 − x1d| <= [{:.3g}, {:.3g}, {:.3g}] rad after {} for every start and disturbance of the "
                          "class (reachable tube, {})",
                          g.tube[0], g.tube[1], g.tube[2], g.tube_after.empty() ? "settling" : g.tube_after, g.tube_evidence);
  else if (!g.tube.empty())
    g.text += "; the reachable tube bounds no attitude error (it stopped before the horizon: R.peak_error not applicable)";
  return g;
}

}  // namespace quadcert::reports
