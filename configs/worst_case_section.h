// The `worst_case:` section of a parameter file (configs/paper_s2.yaml shows every key). Each key
// is stated once, in the field tables below (configs/fields.h): they drive read_worst_case and the
// schema of the section (add_worst_case_schema, docs/CONFIG.md).
#pragma once

#include <string>
#include <vector>

#include "analysis/worst_case_params.h"
#include "configs/config.h"
#include "configs/fields.h"
#include "configs/schema.h"

namespace quadcert::config {

struct WorstCaseConfig {
  /// The run (controller) searched: "" = the first run of the file.
  std::string controller;
  /// Every setting of the search (horizon defaults to simulation.horizon).
  analysis::WorstCaseParams params;
};

/// worst_case: the objective (κ sharpness, β, δ saturation width), horizon T (s), RK4 step (s),
/// the starts, screen and global stage, Ipopt/SLP budget, the confirmation tolerances and the CI
/// threshold (objective unit). `controller` (WorstCaseConfig::controller), the sub-sections and
/// `ipopt` are documented here and read by read_worst_case on their own.
const std::vector<Field<analysis::WorstCaseParams>>& worst_case_fields();
/// worst_case.class: the class of Assumption 1 — N knots, D_j (rad/s²), ϑ_j (rad/s³), S steps of
/// height H̄_j (rad/s²) at τ_s (s). A key given is recorded in WorstCaseParams::class_given.
const std::vector<Field<analysis::WorstCaseParams>>& worst_case_class_fields();
/// worst_case.inertia: ρ (1), the relative half-width of the plant's inertia box.
const std::vector<Field<analysis::WorstCaseParams>>& worst_case_inertia_fields();
/// worst_case.initial_attitude: the half-width a (rad) of the box of x1(t0).
const std::vector<Field<analysis::WorstCaseParams>>& worst_case_initial_attitude_fields();
/// worst_case.resim: the dopri5 confirmation run's tolerances (1, state units) and steps (s).
const std::vector<Field<analysis::WorstCaseParams>>& worst_case_resim_fields();

/// Reads and validates cfg.worst_case (absent: all defaults). Throws InputError with every
/// problem, with line and column.
WorstCaseConfig read_worst_case(const Config& cfg);

/// Appends the sections worst_case, worst_case.class, worst_case.inertia,
/// worst_case.initial_attitude and worst_case.resim of the schema (docs/CONFIG.md), their keys
/// from the tables above.
void add_worst_case_schema(std::vector<SectionDoc>& s);

}  // namespace quadcert::config
