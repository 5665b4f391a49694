#include "studies/paper/fig3_csv.h"

#include <fmt/format.h>

#include "reports/formats/csv_number.h"

namespace quadcert::studies {

std::string fig3_csv(const std::vector<controllers::ScalarRecord>& records, std::size_t stride) {
  if (stride == 0) stride = 1;
  fmt::memory_buffer b;
  fmt::format_to(std::back_inserter(b), "t,x,d,dhat_fdo,dhat_hom\n");
  for (std::size_t i = 0; i < records.size(); i += stride) {
    const auto& r = records[i];
    for (double v : {r.t, r.x, r.d, r.dhat_fdo, r.dhat_hom}) {
      reports::append_csv_number(b, v);
      b.push_back(',');
    }
    b.resize(b.size() - 1);
    b.push_back('\n');
  }
  return fmt::to_string(b);
}

}  // namespace quadcert::studies
