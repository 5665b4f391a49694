#include "configs/certify_config.h"

#include "configs/margins_section.h"

namespace quadcert::config {

analysis::CertifyWithMargins certify_config(const Config& cfg, const proofs::CertifyOptions& opts) {
  const MarginsConfig mc = read_margins(cfg);
  analysis::MarginGate gate;
  gate.controller = mc.controller;
  gate.params = mc.params;
  gate.thresholds = mc.thresholds;
  return analysis::certify_with_margins(cfg, cfg.certify, opts, gate);
}

}  // namespace quadcert::config
