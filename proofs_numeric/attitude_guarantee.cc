#include "proofs_numeric/attitude_guarantee.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace quadcert::proofs {

AttitudeGuarantee attitude_guarantee(const std::vector<Check>& checks, double lambda1_bound, double band) {
  AttitudeGuarantee g;
  g.theorem1 = std::numeric_limits<double>::quiet_NaN();
  g.band = band;
  double v_res = std::numeric_limits<double>::quiet_NaN();
  for (const Check& c : checks) {
    if (c.id == "T1s.residual" && c.evidence != CheckEvidence::kNotApplicable && std::isfinite(c.value) && c.value >= 0) {
      v_res = c.value;
      g.theorem1 = std::sqrt(2 * c.value) + lambda1_bound;
      g.theorem1_evidence = c.evidence;
    }
    if (c.id == "R.peak_error") {
      // the value is the tube's bound whenever the tube was completed — also when an attack
      // refuted the row's band (the band was too tight, the bound still holds); not_applicable:
      // the tube stopped, it bounds nothing
      const bool bound = (c.evidence == CheckEvidence::kProved || c.evidence == CheckEvidence::kRefuted) && std::isfinite(c.value);
      g.tube.push_back(bound ? c.value : std::numeric_limits<double>::quiet_NaN());
      g.tube_evidence = CheckEvidence::kProved;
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
                         g.theorem1, std::sqrt(2 * v_res), v_res, lambda1_bound, *g.theorem1_evidence, g.theorem1 / band, band);
  } else {
    g.text = "guaranteed attitude error: none from Theorem 1 (T1s.residual is not applicable)";
  }
  bool tube_all = g.tube.size() == 3;
  for (double v : g.tube) tube_all = tube_all && std::isfinite(v);
  if (tube_all)
    g.text += fmt::format("; |x1 − x1d| <= [{:.3g}, {:.3g}, {:.3g}] rad after {} for every start and disturbance of the "
                          "class (reachable tube, {})",
                          g.tube[0], g.tube[1], g.tube[2], g.tube_after.empty() ? "settling" : g.tube_after, *g.tube_evidence);
  else if (!g.tube.empty())
    g.text += "; the reachable tube bounds no attitude error (it stopped before the horizon: R.peak_error not applicable)";
  return g;
}

Check attitude_band_row(const std::vector<Check>& checks, double lambda1_bound, double band) {
  const AttitudeGuarantee g = attitude_guarantee(checks, lambda1_bound, band);
  Check c;
  c.id = "G.attitude_band";
  c.channel = "all";
  c.form = CheckForm::kSound;
  c.ref = "Theorem 1 with (10), or the reachable tube (docs/proofs/reach.md): the guarantee against the spec band";
  c.latex = R"(\sup_{t\ge T}|x_{1,j}-x_{1d,j}|\le b_j,\ j=p,q,r)";
  c.value = c.margin = std::numeric_limits<double>::quiet_NaN();
  // the tube, when completed on all three channels: its proved bounds against its own bands
  double tube_max = -1, tube_margin = std::numeric_limits<double>::infinity();
  int tube_rows = 0;
  for (const Check& k : checks)
    if (k.id == "R.peak_error" && (k.evidence == CheckEvidence::kProved || k.evidence == CheckEvidence::kRefuted) && std::isfinite(k.value) &&
        std::isfinite(k.margin)) {
      ++tube_rows;
      tube_max = std::max(tube_max, k.value);
      tube_margin = std::min(tube_margin, k.margin);
    }
  if (tube_rows == 3) {
    c.value = tube_max;
    c.margin = tube_margin;
    c.holds = tube_margin >= 0;
    c.evidence = CheckEvidence::kProved;
    c.note = fmt::format("reachable tube (proved for every start and disturbance of the class): |x1 − x1d| <= {:.3g} rad "
                         "after {} (largest channel) vs the band: margin {:.3g} rad{}",
                         tube_max, g.tube_after.empty() ? "settling" : g.tube_after, tube_margin,
                         c.holds ? "" : " — the proved bound does NOT fit the band (the band may still hold: the tube "
                                        "over-approximates; R.peak_error's attack is a lower bound on the truth)");
    if (std::isfinite(g.theorem1))
      c.note += fmt::format("; Theorem 1 alone guarantees {:.3g} rad ({})", g.theorem1, *g.theorem1_evidence);
  } else if (std::isfinite(g.theorem1)) {
    c.value = g.theorem1;
    c.margin = band - g.theorem1;
    c.holds = c.margin >= 0;
    c.evidence = *g.theorem1_evidence;
    c.note = fmt::format("Theorem 1 (sound form): eventually |x1 − x1d| <= sqrt(2 V_res) + λ̄1 = {:.3g} rad per channel, "
                         "{:.3g}× the settle band {:.3g} rad{}",
                         g.theorem1, g.theorem1 / band, band,
                         c.holds ? "" : " — the guarantee does NOT fit the band");
    if (!g.tube.empty()) c.note += "; the reachable tube stopped before its horizon (R.peak_error not applicable)";
  } else {
    c.evidence = CheckEvidence::kNotApplicable;
    c.note = "not applicable: no guarantee to compare (T1s.residual is not applicable and the file has no completed "
             "reachable tube)";
  }
  if (!c.holds) {
    const bool gainless = !(tube_rows == 3) && lambda1_bound >= band;
    c.hint.margin_unit = "rad";
    c.hint.text =
        tube_rows == 3
            ? fmt::format("the proved tube exceeds the band: a gain that shrinks R.peak_error (see its rows), a smaller "
                          "disturbance class or start box (reach.class, reach.start), or a wider spec band (reach.band)")
        : gainless
            ? fmt::format("no gain can fix this from Theorem 1 alone: its bound includes λ̄1 = certify.box.lambda1 = "
                          "{:.3g} rad, already {} the band {:.3g} rad; add a reach: section (quadcert reach: the "
                          "reachable tube proves a band for every disturbance of the class), or state a wider "
                          "metrics.settle_band",
                          lambda1_bound, lambda1_bound > band ? "above" : "at", band)
            : fmt::format("shrink V_res (larger h1, h2: the T1s rows' gains) below (band − λ̄1)²/2 = {:.3g}, or add a "
                          "reach: section (the reachable tube proves a band for every disturbance of the class)",
                          0.5 * (band - lambda1_bound) * (band - lambda1_bound));
  }
  return c;
}

}  // namespace quadcert::proofs
