#include "configs/certify_config.h"

#include <cmath>
#include <limits>

#include "configs/margins_section.h"
#include "configs/reach_section.h"

namespace quadcert::config {

analysis::CertifyWithMargins certify_config(const Config& cfg, const proofs::CertifyOptions& opts) {
  const MarginsConfig mc = read_margins(cfg);
  analysis::MarginGate gate;
  gate.controller = mc.controller;
  gate.params = mc.params;
  gate.thresholds = mc.thresholds;
  analysis::CertifyWithMargins out = analysis::certify_with_margins(cfg, cfg.certify, opts, gate);
  if (cfg.reach.IsDefined() && !cfg.reach.IsNull() && !cfg.fig3) {
    const ReachConfig rc = read_reach(cfg);
    if (rc.certify) {
      const RunSpec& run = cfg.run(rc.run);
      out.reach = analysis::reach_study(cfg.loop_for(run), rc.study);
      add_reach_rows(*out.reach, run.label, out.result);
    }
  }
  return out;
}

void add_reach_rows(const analysis::ReachStudyResult& st, const std::string& run_label, proofs::CertifyResult& r) {
  static const char* const kChannel[3] = {"p", "q", "r"};
  for (const analysis::ReachRow& row : st.rows) {
    proofs::Check c;
    const std::size_t br = row.id.find('[');
    c.id = row.id.substr(0, br);
    c.channel = br == std::string::npos ? "all" : kChannel[row.id[br + 1] - '0'];
    c.form = "sound";
    c.value = row.value;
    c.margin = std::isfinite(row.limit) && std::isfinite(row.value) ? row.limit - row.value
                                                                      : std::numeric_limits<double>::quiet_NaN();
    c.holds = row.holds;
    c.ref = "reachable tube of the run '" + run_label + "' for every start and disturbance of reach: (docs/proofs/reach.md)";
    c.note = row.claim + "; " + row.note;
    c.evidence = row.evidence == "proved" ? "proved" : "not_applicable";
    // "--require none" (the policy asks for nothing on purpose) leaves them informative too.
    const bool none = r.policy.require.size() == 1 && r.policy.require.front() == "none";
    c.required = !none && (c.id == "R.peak_error" || c.id == "R.settle" || c.id == "R.attitude_domain");
    r.checks.push_back(c);
    if (c.required && !c.holds) r.failed_summary += (r.failed_summary.empty() ? "" : ", ") + c.id + "[" + c.channel + "]";
  }
  r.certified = proofs::certified(r.checks);
  r.runs_note += "; reachable tube on the run '" + run_label + "' (" + st.status + ")";
}

}  // namespace quadcert::config
