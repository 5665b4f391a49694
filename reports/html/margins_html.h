// The report's margins section, from margins.json and the files it names, whichever
// command wrote them (`quadcert margins`, or reproduce's Scenario 2 margins):
//   - the spec the margins were bisected against and the nominal run's metric;
//   - a table of the margins: value, bracket [passing, failing], tolerance, simulations, status,
//     evidence (always `simulated`), and where a coarse scan passed again past the edge;
//   - the saturation profile per channel;
//   - per margin, the spec metric against the scaled parameter (scans/<margin>.csv, every scan and
//     bisection point), the spec line metric = 1 (the spec is met iff metric <= 1,
//     analysis/margins.h) and the found edge;
//   - with motors: the attainable moment set as three 2-D projections (p–q, p–r, q–r: the outline
//     of the projection of the CGAL hull's vertices, the file's ±u_max box, the commanded torque of
//     the nominal run) and the signed distance of that torque to the set's boundary over time.
#pragma once

#include <nlohmann/json.hpp>
#include <array>
#include <vector>

#include "reports/html/section.h"
#include "reports/html/run_inputs.h"

namespace quadcert::reports {

/// The section. Throws InputError when margins.json lacks a field a table or plot needs.
Section margins_section(const MarginsInputs& in);

/// The outline of the projection of `vertices` (3-D points) on the coordinates (a, b): their 2-D
/// convex hull (Boost.Geometry), counter-clockwise, closed (first point repeated).
std::vector<std::array<double, 2>> projected_outline(const std::vector<std::array<double, 3>>& vertices, int a, int b);

}  // namespace quadcert::reports
