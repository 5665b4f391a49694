#include "controllers/fdo.h"

#include "common/validate.h"

namespace quadcert::controllers {

Problems FdoParams::validate(std::string_view prefix) const {
  Problems out;
  check_positive(out, join_field(prefix, "A1"), A1);
  check_positive(out, join_field(prefix, "A2"), A2);
  check_positive(out, join_field(prefix, "k"), k);
  return out;
}

}  // namespace quadcert::controllers
