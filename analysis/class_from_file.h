// The default disturbance class of the worst-case search, derived from the parameter file's own
// disturbance ("the class follows the file").
//
// Over the search horizon [t0, t0 + T], with d the file's disturbance (loop.disturbance, in rad/s²):
//   D_j = sup_t |d_j(t)|     (model::Disturbance::magnitude_bound of the kind: exact for every kind
//                             but sums of several sines; plus Σ|H_{s,j}| of the file's `steps:`
//                             before t0 + T — the triangle inequality, an upper bound),
//   ϑ_j = sup_t |ḋ_j(t)|     between jumps (model::Disturbance::rate_bound),
//   steps: every jump of d at τ_s in (t0, t0 + T) — the `steps:` list of the file and the kind's own
//          discontinuities (Table 1 at 2 s and 6 s) — becomes a step of the class at τ_s, with
//          H̄_j = max_s |d_j(τ_s⁺) − d_j(τ_s⁻)|. Such a class BREAKS Assumption 1 (a step has an
//          infinite ḋ), and says so (DisturbanceClass::breaks_assumption1).
// A key given explicitly (worst_case.class.D, .rate) replaces its derived value; the three step keys
// (steps, step_height, step_times) are one group: if any of them is given, none is derived (the
// others keep their defaults: no step heights, times spread evenly). `knots` is never derived.
//
// A derived D_j or ϑ_j that is zero (a zero disturbance; a constant one has ϑ = 0) or not finite is
// refused with an InputError naming the key to give: the search needs a class with |d_j| and |ḋ_j|
// free on every axis (a class of constants is not searched). No silent fallback.
#pragma once

#include <string>

#include "analysis/disturbance_class.h"
#include "analysis/class_from_file_params.h"
#include "model/disturbance.h"

namespace quadcert::analysis {

inline constexpr const char* kDerivedFromDisturbance = "derived from disturbance";

/// The class searched, with where each field came from.
struct ResolvedClass {
  DisturbanceClassParams params;
  ClassSources source;
  bool derived = false;  ///< at least one field is derived from the file
};

/// The class of the search: `given` where `keys` names a source, the file's disturbance `file`
/// over [t0, t0 + horizon] elsewhere (see the file comment). Throws InputError when a derived
/// bound or rate is zero or not finite (every such problem, with the key to set).
ResolvedClass class_from_file(const model::DisturbanceParams& file, double t0, double horizon,
                              const DisturbanceClassParams& given, const ClassSources& keys);

/// The class exactly as given (library callers that set every field): every source "as given".
ResolvedClass class_as_given(const DisturbanceClassParams& given);

}  // namespace quadcert::analysis
