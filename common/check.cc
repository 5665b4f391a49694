#include "common/check.h"

#include <string>

#include "common/errors.h"

namespace quadcert::detail {

void demand_failed(const char* condition, const char* reason, const char* file, int line) {
  throw InternalError(std::string("invariant broken: ") + condition + " (" + reason + ") at " + file + ":" +
                      std::to_string(line));
}

}  // namespace quadcert::detail
