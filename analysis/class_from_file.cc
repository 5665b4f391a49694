#include "analysis/class_from_file.h"

#include <algorithm>
#include <cmath>

#include "common/validate.h"

namespace quadcert::analysis {
namespace {

std::string vec_text(const Vec3d& v) {
  return "[" + format_value(v[0]) + ", " + format_value(v[1]) + ", " + format_value(v[2]) + "]";
}

// A derived bound must be finite and > 0 on every axis (the class needs room on every axis).
void check_derived(Problems& out, const char* key, const Vec3d& v, const char* what, const model::DisturbanceParams& file) {
  std::string axes;
  for (int j = 0; j < 3; ++j)
    if (!(std::isfinite(v[j]) && v[j] > 0)) axes += std::string(axes.empty() ? "" : ", ") + kChannel[j];
  if (axes.empty()) return;
  out.push_back({std::string("worst_case.class.") + key, vec_text(v) + " (" + kDerivedFromDisturbance + ")",
                 std::string("must be finite and > 0 on every axis: the file's disturbance (kind ") +
                     std::string(model::to_string(file.kind)) + ") has " + what + " on axis " + axes +
                     " over the horizon, so the derived class leaves nothing to search there; give worst_case.class." +
                     key + " explicitly"});
}

}  // namespace

ResolvedClass class_as_given(const DisturbanceClassParams& given) {
  ResolvedClass r;
  r.params = given;
  const std::string g = "as given";
  r.source = {g, g, g, g, g, g};
  return r;
}

ResolvedClass class_from_file(const model::DisturbanceParams& file, double t0, double horizon,
                              const DisturbanceClassParams& given, const ClassSources& keys) {
  ResolvedClass r;
  r.params = given;
  r.source = keys;
  if (r.source.knots.empty()) r.source.knots = "default";
  const model::Disturbance d(file);
  const double t1 = t0 + horizon;
  Problems problems;
  if (keys.D.empty()) {
    // sup |d| of the kind itself, plus |H| of the file's steps that act in the window (triangle
    // inequality; model::Disturbance::magnitude_bound adds every step, also those after t1)
    model::DisturbanceParams kind_only = file;
    kind_only.steps.clear();
    r.params.bound = model::Disturbance(kind_only).magnitude_bound(t0, t1);
    for (const model::DisturbanceStep& st : file.steps)
      if (st.time < t1) r.params.bound += std::abs(file.scale) * st.height.cwiseAbs();
    r.source.D = kDerivedFromDisturbance;
    r.derived = true;
    check_derived(problems, "D", r.params.bound, "|d| = 0", file);
  }
  if (keys.rate.empty()) {
    r.params.rate = d.rate_bound(t0, t1);
    r.source.rate = kDerivedFromDisturbance;
    r.derived = true;
    check_derived(problems, "rate", r.params.rate, "|d'| = 0 (or no finite rate bound)", file);
  }
  if (!keys.any_step_key()) {
    r.params.steps = 0;
    r.params.step_times.clear();
    r.params.step_height = Vec3d::Zero();
    for (const model::DisturbanceJump& jmp : d.jumps(t0, t1)) {
      if (!(jmp.time < t1)) continue;  // a jump at the very end acts on no step of the horizon
      ++r.params.steps;
      r.params.step_times.push_back(jmp.time);
      r.params.step_height = r.params.step_height.cwiseMax(jmp.size.cwiseAbs());
    }
    r.source.steps = r.source.step_height = r.source.step_times = kDerivedFromDisturbance;
    r.derived = true;
  } else {
    for (std::string* s : {&r.source.steps, &r.source.step_height, &r.source.step_times})
      if (s->empty()) *s = "default (the step keys are set together)";
  }
  throw_if_any(problems);
  return r;
}

}  // namespace quadcert::analysis
