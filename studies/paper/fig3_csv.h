// fig3.csv: the Fig. 3 scalar observer comparison, columns t,x,d,dhat_fdo,dhat_hom.
#pragma once

#include <string>
#include <vector>

#include "controllers/homogeneous_observer.h"

namespace quadcert::studies {

/// CSV text of `records` at every `stride`-th row (10 significant digits, deterministic).
std::string fig3_csv(const std::vector<controllers::ScalarRecord>& records, std::size_t stride = 1);

}  // namespace quadcert::studies
