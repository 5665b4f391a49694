#include "reports/fig3_csv.h"

#include <fmt/format.h>

namespace quadcert::reports {

std::string fig3_csv(const std::vector<controllers::ScalarRecord>& records, std::size_t stride) {
  if (stride == 0) stride = 1;
  fmt::memory_buffer b;
  fmt::format_to(std::back_inserter(b), "t,x,d,dhat_fdo,dhat_hom\n");
  for (std::size_t i = 0; i < records.size(); i += stride) {
    const auto& r = records[i];
    fmt::format_to(std::back_inserter(b), "{:.10g},{:.10g},{:.10g},{:.10g},{:.10g}\n", r.t, r.x + 0.0, r.d + 0.0,
                   r.dhat_fdo + 0.0, r.dhat_hom + 0.0);
  }
  return fmt::to_string(b);
}

}  // namespace quadcert::reports
