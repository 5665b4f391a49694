// Region of attraction by cell mapping on a 2-D slice (ANALYSIS.md §D; Hsu, "Cell-to-Cell
// Mapping", 1987). cell_map.cc is the only translation unit that includes SuiteSparse.
//
// The slice's box is cut into nx × ny cells; one extra "sink" cell stands for everything outside
// the box (and for diverged or singular runs). Cells whose centre lies in the system's target set
// (converged(t0, x)) are made absorbing: the process stops where a sampled run would stop.
//  - Simple cell mapping (SCM): the centre of cell i, mapped through the flow for time τ, lands in
//    the image cell j = C(i); the transition graph has one edge per cell.
//  - Generalised cell mapping (GCM): M sample points per cell (uniform in the cell), each with a
//    random parameter w (uniform in [−a, a]^param_dim, held for τ: the "random disturbance"),
//    give P(i → j) = (number of samples landing in j) / M.
// The transition matrix is sparse (CXSparse, column i = the source cell). Its strongly connected
// components (cs_scc) that no edge leaves are the attractors ("persistent groups"); a closed class
// that contains a target cell is the target, the sink's class is "escape", any other closed class
// is another attractor (a periodic orbit, or an artefact of the discretisation). The basin of the
// target is the set of cells from which it can be reached (cs_reach on the transposed graph).
// With GCM the capture probability x of the target solves the absorbing-chain equations
//   (I − Q) x = r,   Q = P restricted to the transient cells, r_i = Σ_{j in target} P(i → j),
// by UMFPACK (x = 1 on the target class, 0 on every other closed class).
//
// Caveats, stated with every result: the map is the τ-map started at t0, exact for autonomous (or
// τ-periodic) systems only; on a slice of a higher-dimensional system the off-slice coordinates
// are projected out after each step (the slice is treated as invariant).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "analysis/roa_sampling.h"
#include "analysis/roa_system.h"
#include "analysis/roa_trajectory.h"
#include "analysis/cell_map_params.h"

namespace quadcert::analysis::roa {

/// One transition of a finite Markov chain.
struct Transition {
  int from = 0, to = 0;
  double p = 1.0;  ///< probability (transitions with the same (from, to) are summed)
};

/// What the sparse graph analysis of a chain gives.
struct ChainAnalysis {
  int states = 0;
  int components = 0;              ///< strongly connected components
  std::vector<int> component;      ///< per state
  std::vector<char> closed;        ///< per component: no transition leaves it
  int closed_components = 0;
  int target_components = 0;       ///< closed components holding a target state
  std::vector<char> reaches_target;  ///< per state: a path to a target state exists
  std::vector<double> capture;     ///< per state: probability of absorption in the target (if solved)
};

/// Analyses the chain on `states` states. Target states are made absorbing (their outgoing
/// transitions are replaced by a self-loop). `solve`: also the capture probabilities by UMFPACK.
/// Every state's outgoing probabilities must sum to 1 (asserted to 1e-9); throws NumericalError
/// when UMFPACK fails.
ChainAnalysis analyse_chain(int states, const std::vector<Transition>& transitions, const std::vector<char>& target,
                            bool solve);

struct CellMapResult {
  int nx = 0, ny = 0;
  Slice slice;
  double cell_area = 0.0;
  std::vector<int> image;         ///< SCM image cell per cell (nx·ny = the sink); index ix + nx·iy
  std::vector<char> target;       ///< per cell: centre in the target set
  ChainAnalysis scm;              ///< graph analysis of the SCM (states nx·ny + 1)
  double scm_basin_area = 0.0;    ///< area of the cells that reach the target under SCM
  int scm_other_attractors = 0;   ///< closed classes that are neither target nor escape
  bool has_gcm = false;
  ChainAnalysis gcm;              ///< with capture probabilities
  double gcm_capture_area = 0.0;  ///< Σ capture · cell area
  double gcm_sure_area = 0.0;     ///< area of the cells with capture >= 1 − 1e-9
  long gcm_nonzeros = 0;          ///< distinct transitions of the GCM matrix
  int target_cells = 0;           ///< cells whose centre is in the target set
  /// Non-empty when the result is degenerate, e.g. no cell in the target set (on a slice of a
  /// higher-dimensional system the base point's off-slice coordinates must lie in the target).
  std::string message;
  /// What makes the map unreliable, one sentence each (`quadcert roa` prints them on stderr): a
  /// target set of at most one cell (simple cell mapping of the reversed Van der Pol with a
  /// 0.01-radius target on 41 × 41 cells finds a basin of 0.02 of ~10, 0.2 %, with 120 spurious
  /// classes), closed classes that are neither the target nor the escape (spurious attractors of
  /// the discretisation, or periodic orbits).
  std::vector<std::string> warnings;
  double map_seconds = 0.0;       ///< time spent integrating
  double graph_seconds = 0.0;     ///< time spent in CXSparse / UMFPACK
};

CellMapResult cell_map(const OdeSystem& sys, const Slice& slice, const CellMapParams& p);

}  // namespace quadcert::analysis::roa
