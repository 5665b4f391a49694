// What `quadcert roa` computes and writes, as a library call (the app only maps flags): the
// region-of-attraction study of one run of a parameter file
// (analysis/roa_study.h) and the texts of roa.json, roa_samples.csv, roa_slice_<slice>.csv and
// roa_cells_<slice>.csv.
//
// roa.json: provenance (config, SHA-256, version, git revision, resolved parameters, defaults,
// warnings), the run, the classification rules, the integrator, the 6-D box (design, counts,
// measures, the CGAL attitude-projection hulls), `certified` (Theorem 1's V: status, level c, coefficients, evidence, confirmation counts — or
// not applicable with the reason)
// and per slice the sampled estimate with its hulls, the cell map (SuiteSparse) and the
// disagreement between the two, certified ⊆ sampled-converged and the {V <= c} mask. Evidence throughout: `sampled` (no counterexample among N).
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "analysis/roa_study.h"
#include "configs/config.h"
#include "configs/roa_section.h"

namespace quadcert::studies {

struct RoaResult {
  std::string run;                              ///< the run's label
  analysis::roa::QuadrotorRoaStudy study;
  nlohmann::json json;                          ///< roa.json
  std::string samples_csv;                      ///< roa_samples.csv: e_phi..r, class, t_converge
  std::map<std::string, std::string> cell_csvs; ///< roa_cells_<slice>.csv by file name
  /// roa_slice_<slice>.csv by file name: the slice's samples (x, y, outcome as its index in
  /// roa.json's outcome_codes, t_converge), for the report's scatter.
  std::map<std::string, std::string> slice_csvs;
};

/// Runs the study of run `rc.controller` of `cfg` ("" = the first) with the settings `rc`.
/// Throws InputError (unknown run, invalid settings, a sampled-data loop) and NumericalError.
RoaResult run_roa(const config::Config& cfg, const config::RoaConfig& rc,
                       const analysis::roa::RoaProgressFn& progress = {});

}  // namespace quadcert::studies
