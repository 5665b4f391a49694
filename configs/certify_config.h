// `quadcert certify` of a loaded parameter file: the theorems' checks (proofs::certify with the
// `certify:` section) plus the gateable margin rows M.<margin> of `margins.thresholds:`
// (analysis/margin_checks.h), measured with the `margins:` section's spec and scan. The one entry
// point of `quadcert certify`, `quadcert reproduce` and the Python module, so their certificates
// agree.
#pragma once

#include "analysis/margin_checks.h"
#include "configs/config.h"

namespace quadcert::config {

/// Reads the margins settings (read_margins) and runs analysis::certify_with_margins. Throws
/// InputError / NumericalError as those do.
analysis::CertifyWithMargins certify_config(const Config& cfg, const proofs::CertifyOptions& opts = {});

}  // namespace quadcert::config
