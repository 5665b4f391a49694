#include "apps/config_warnings.h"

namespace quadcert::apps {

void print_warnings(const config::Config& cfg, std::ostream& err) {
  for (const Problem& w : cfg.warnings) err << "warning: " << w.str() << "\n";
}

}  // namespace quadcert::apps
