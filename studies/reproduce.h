// The paper's Section 4 reproduced as one library call: `quadcert reproduce`, the
// Python module's quadcert.reproduce and any C++ user call run_reproduce() and get every file of the
// run directory as text; write_reproduce() writes them all or nothing (reports/formats/output_dir.h).
//
// What it computes (the configs are paper_s1.yaml, paper_s2.yaml and paper_fig3.yaml of a
// directory):
//   s1_facm s1_ndi s2_fdoacm s2_facm s2_ccfntsm fig3   the simulations (plotted CSV at 5 ms, full/ at the file's rate)
//   certificate_paper_s1.json certificate_paper_s2.json   studies::run_certify, as `quadcert certify`
//   worst_case.json worst_disturbance.csv trajectory.csv worst_progress.csv   Scenario 2's worst case (worst_case)
//   margins.json scans/ edges/        Scenario 2's margins (margins)
//   roa.json roa_*.csv                Scenario 2's FDOACM region of attraction (roa)
//   summary.json                      configs (text + SHA-256), runs, claims of MODEL.md §7, certificate verdicts
//   index.html                        the report, rendered from exactly these texts (as `quadcert report`)
// Every task (simulation, certificate, analysis) is one item of process_map, so with
// jobs > 1 they run in forked workers (Ipopt's MUMPS is not thread-safe) and the texts are
// byte-identical for every `jobs`. Bad settings in the files are found before any work starts.
// Nothing is printed: progress lines go to the optional callback.
#pragma once

#include <functional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "common/errors.h"
#include "reports/formats/output_dir.h"
#include "reports/html/run_inputs.h"

namespace quadcert::studies {

struct ReproduceOptions {
  /// Directory holding paper_s1.yaml, paper_s2.yaml, paper_fig3.yaml.
  std::string configs_dir;
  /// Scenario 2's worst-case search: "config" (paper_s2.yaml's worst_case: settings), "quick"
  /// (2 starts × 15 iterations, 32 screened members) or "none".
  std::string worst_case = "config";
  /// Scenario 2's margins: "config" (the margins: section) or "none".
  std::string margins = "config";
  /// Scenario 2's ROA: "quick" (the roa: section at ≤ 2,048 box samples, ≤ 512 per slice,
  /// ≤ 100 × 100 cells), "config" (the section as it is) or "none".
  std::string roa = "quick";
  /// Worker processes (the texts do not depend on it), 1–64.
  int jobs = 1;
  /// The run directory's name as the page and its messages show it.
  std::string out_label = "out/reproduce";
  Problems validate() const;
};

/// A progress line (e.g. "s2_fdoacm (paper_s2, FDOACM) simulated in 0.41 s, …").
using ReproduceProgress = std::function<void(const std::string&)>;

struct ReproduceResult {
  /// Every file of the run directory by relative path (full/*.csv and index.html included).
  reports::FileTexts files;
  /// The parsed summary.json.
  nlohmann::json summary;
  int claims_hold = 0, claims_total = 0;
  double wall_s = 0.0;
};

/// Throws InputError for bad options or files (before any work), NumericalError when a
/// simulation or analysis cannot produce a result.
ReproduceResult run_reproduce(const ReproduceOptions& options, const ReproduceProgress& progress = {});

/// Writes every file of `r` into `out` and commits it (all or nothing). Create the OutputDir
/// before run_reproduce() so that a directory that cannot be made is refused before the work.
void write_reproduce(const ReproduceResult& r, reports::OutputDir& out);

}  // namespace quadcert::studies
