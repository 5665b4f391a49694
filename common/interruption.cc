#include "common/interruption.h"

#include <utility>

namespace quadcert {

namespace detail {
thread_local InterruptionScope* current_interruption_scope = nullptr;
}

InterruptionScope::InterruptionScope(std::function<bool()> should_stop)
    : should_stop_(std::move(should_stop)), outer_(detail::current_interruption_scope),
      last_check_(std::chrono::steady_clock::now()) {
  detail::current_interruption_scope = this;
}

InterruptionScope::~InterruptionScope() { detail::current_interruption_scope = outer_; }

bool InterruptionScope::poll(bool counted) {
  if (requested_) return true;
  if (counted && ++calls_ < kCallsPerCheck) return false;
  calls_ = 0;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_check_ < kCheckPeriod) return false;
  last_check_ = now;
  if (should_stop_ && should_stop_()) requested_ = true;
  return requested_;
}

bool interruption_requested() {
  InterruptionScope* s = detail::current_interruption_scope;
  return s != nullptr && s->poll(false);
}

void clear_interruption_scope_in_child() { detail::current_interruption_scope = nullptr; }

}  // namespace quadcert
