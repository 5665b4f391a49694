// The always-armed invariant check (Drake's DRAKE_DEMAND; there is no debug-only tier).
//
//   QUADCERT_DEMAND(lo <= hi, "an interval's bounds are ordered");
//
// A condition that a result's soundness rests on — an interval's bounds ordered, a prover given an
// objective, a distribution's rows summing to 1 — is checked in Release builds too: `assert` is
// compiled out under -DNDEBUG, and a proof that silently runs on a broken invariant is not a proof.
// A failed check throws InternalError naming the condition, its reason and file:line; it is a bug
// in quadcert, never the user's input (input is validated by the Params' validate() and throws
// InputError). The branch is marked unlikely, and the failure path is out of line, so a check in
// the prover's inner loop costs one compare.
#pragma once

namespace quadcert::detail {

/// Throws InternalError("internal invariant broken: <condition> (<reason>) at <file>:<line>").
[[noreturn]] void demand_failed(const char* condition, const char* reason, const char* file, int line);

}  // namespace quadcert::detail

/// Checks `condition` in every build type; throws quadcert::InternalError when it is false.
/// `reason` is a string literal saying what the invariant means.
#define QUADCERT_DEMAND(condition, reason)                                       \
  do {                                                                           \
    if (!(condition)) [[unlikely]]                                               \
      ::quadcert::detail::demand_failed(#condition, reason, __FILE__, __LINE__); \
  } while (false)
