#include "proofs_numeric/settling_row.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "proofs_numeric/theorem1.h"

namespace quadcert::proofs {

using controllers::Record;

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
std::string g4(double v) {
  if (std::isnan(v)) return "n/a";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return fmt::format("{:.4g}", v);
}
}  // namespace

double v1_of(const Record& r, int j) {
  if (j >= 0) return 0.5 * r.e1[j] * r.e1[j] + 0.5 * r.e2[j] * r.e2[j];
  return 0.5 * r.e1.squaredNorm() + 0.5 * r.e2.squaredNorm();
}

void grade_contradicted(Check& c) {
  c.holds = false;
  c.vacuous = false;
  c.evidence = CheckEvidence::kRefuted;
}

Check settling_check(const std::string& id, const std::string& ch, CheckForm form, const PracticalBound& b,
                     const std::vector<Record>& recs, int j, double horizon, const std::string& latex) {
  Check c{id, ch, form, kNaN, kNaN, false, false, "Theorem 1, eq. (27) with Lemma 4", "", latex};
  c.evidence = CheckEvidence::kSampled;  // the premise (27) is checked by the falsifier T1*.direct only
  if (!b.applicable) {
    c.note = "not applicable: Lemma 4 needs h1 > 0 and h2 > 0";
    c.evidence = CheckEvidence::kNotApplicable;
    return c;
  }
  // Measured: entry into V <= max(V_res, 1e-6·V0) for good. When Δ = 0 the bound claims V = 0 at T,
  // which a simulation only reaches up to round-off and the guard ε of ẋ2d; 1e-6·V0 (|e| down by
  // 1e-3) stands for "zero" there.
  const double V0 = recs.empty() ? 0.0 : v1_of(recs.front(), j);
  const double level = std::max(b.residual, 1e-6 * V0);
  const double t_sim = time_in_for_good(recs, [j](const Record& r) { return v1_of(r, j); }, level);
  c.value = b.time;
  const bool inside = V0 <= b.residual;
  const std::string vacuous =
      inside ? fmt::format("; VACUOUS (holds trivially): the initial state (V0 = {}) is already inside the residual "
                           "set V <= {}, the best case — it measures no convergence time (Lemma-4 formula from V0 "
                           "would give {} s)",
                           g4(V0), g4(b.residual), g4(b.time_formula))
             : "";
  bool contradicted = false;
  if (std::isnan(t_sim)) {
    c.margin = b.time - horizon;
    contradicted = b.time < horizon;
    c.note = fmt::format("the simulation is still outside V <= {} at the horizon {} s; bound {} s {}", g4(level),
                         g4(horizon), g4(b.time), contradicted ? "is CONTRADICTED by the simulation" : "is not contradicted");
  } else {
    c.margin = b.time - t_sim;
    if (t_sim > 0) c.ratio_to_simulation = b.time / t_sim;
    contradicted = b.time < t_sim;
    c.note = fmt::format("bound {} s vs simulated entry into V <= {}: {} s (ratio {}){}", g4(b.time), g4(level),
                         g4(t_sim), t_sim > 0 ? g4(b.time / t_sim) : std::string("n/a, inside from the start"),
                         contradicted ? ": the bound is CONTRADICTED by the simulation" : "");
  }
  if (contradicted) {
    // the start inside the residual set does not make a contradicted bound vacuous: it fails
    if (inside) c.note += fmt::format(" (V0 = {} starts inside V <= {}, and the run leaves it)", g4(V0), g4(b.residual));
    grade_contradicted(c);
    return c;
  }
  c.holds = true;
  c.vacuous = inside;
  c.note += vacuous;
  return c;
}

}  // namespace quadcert::proofs
