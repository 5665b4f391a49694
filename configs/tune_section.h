// The `tune:` section of a parameter file (`quadcert tune`; analysis/tune.h holds the
// problem and the method). Every key is optional:
//   tune:
//     free:                         # the gains searched (default: every gain of the run's controller)
//       - controller.C1             #   a shared path: one value for the three channels
//       - observer.k[2]             #   one entry (0-based channel p, q, r)
//       - {path: controller.K1, lo: 1, hi: 20}   # bounds (default [v/4, 4v] of the file's value v)
//     per_channel: false            # default free list: shared paths (false) or [0], [1], [2] (true)
//     objective: margin             # margin | residual | ise
//     margin: 0.05                  # μ: every smooth row entry >= μ·s_i
//     u_margin: 0                   # peak |u_j| <= (1 − u_margin)·u_max_j
//     max_ise_ratio: 2              # accepted ISE <= this × the file's ISE
//     starts: 8                     # Ipopt multi-starts (start 0 = the file's gains)
//     max_iter: 200                 # Ipopt iterations per start
//     backtracks: 6                 # Stage-2 pull-backs per candidate
//     candidates: 3                 # Stage-1 solutions tried by Stage 2
//     ise_evaluations: 400          # Nelder–Mead simulations of objective "ise"
//     seed: 1
//     jobs: 1
// A free path must resolve on the file's YAML tree (configs/param_path.h) to numbers and name a
// gain: controller.{C1..C4, K1..K4, b1}, observer.{A1, A2, k} or a numeric key of ccfntsm.
// (In a flow list [a, b] an indexed path must be quoted: "controller.C1[0]" — YAML reads the
// bare '[' as a nested list.)
// Validated when the file is loaded (every command; the default free list then follows the first
// run), like every other section: every problem at once, with line and column.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "analysis/tune_params.h"
#include "configs/config.h"
#include "configs/fields.h"
#include "configs/schema.h"

namespace quadcert::config {

/// The gain keys a free path may name, by section ("controller", "observer"; "ccfntsm" accepts
/// every numeric key of the file's ccfntsm section and is not listed).
const std::vector<std::string>& tune_gain_keys(const std::string& section);

/// The default free paths for the controller `run_controller` ("ndi": controller C1..C4; "facm":
/// C1..C4, K1..K4, b1; "fdoacm": those and observer A1, A2, k; "ccfntsm": the numeric list keys of
/// the file's ccfntsm section), shared ("controller.C1") or per channel ("controller.C1[0]", …).
std::vector<std::string> default_tune_paths(const Config& cfg, const std::string& run_controller, bool per_channel);

/// Resolves the free variables named by `specs` (path text with optional bounds, NaN = default)
/// on the file's values: file_value (the entries' mean for a shared path) and bounds (default
/// [v/4, 4v]). Problems are appended with the field `field`[i] (e.g. "tune.free[2]", "--free[0]"),
/// or `field` itself when `indexed` is false (the default list: the value names the path).
struct TuneFreeSpec {
  std::string path;
  double lo, hi;  ///< NaN: the default
};
std::vector<analysis::TuneVariable> resolve_tune_free(const Config& cfg, const std::vector<TuneFreeSpec>& specs,
                                                      const std::string& field, Problems& problems, bool indexed = true);

/// The keys of tune:, in the schema's order: the scalar settings of TuneParams (μ = margin, 1),
/// each read by the table; free and per_channel are documented only (read_tune resolves them on
/// the file's gains).
const std::vector<Field<analysis::TuneParams>>& tune_fields();

/// Appends the schema's section tune (docs/CONFIG.md's order).
void add_tune_schema(std::vector<SectionDoc>& s);

/// Reads and validates cfg.tune (absent: the defaults) for the run `run_controller` ("" : the
/// file's first run). Throws InputError with every problem, with line and column.
analysis::TuneParams read_tune(const Config& cfg, const std::string& run_controller);

/// What `--objective`, `--free` (a comma-separated list) and `--jobs` override: they are keys of
/// the section, set on a copy of cfg.tune and validated with it by read_tune (for the file's first
/// run), so a flag breaks the same rules, with the same messages, as the key would.
struct TuneOverrides {
  std::optional<std::string> objective;
  std::optional<std::vector<std::string>> free;
  std::optional<int> jobs;
};
analysis::TuneParams read_tune(const Config& cfg, const TuneOverrides& overrides);

}  // namespace quadcert::config
