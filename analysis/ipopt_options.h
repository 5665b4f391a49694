// Ipopt user options and return statuses, as user input and as text. Ipopt-free header: the
// Ipopt application helpers that the solver code shares are in analysis/ipopt_app.h.
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "common/errors.h"
#include "analysis/ipopt_options_params.h"

namespace quadcert::analysis {

/// Ipopt's ApplicationReturnStatus (IpReturnCodes_inc.h) by its enum name, e.g. "Solve_Succeeded".
std::string ipopt_status_name(int status);
/// The same as a sentence, saying what it means for the worst case found.
std::string ipopt_status_message(int status);
/// True for Solve_Succeeded and Solved_To_Acceptable_Level.
bool ipopt_status_succeeded(int status);

/// Checks user Ipopt options as user input, before any run, against the registry of an
/// Ipopt::IpoptApplication created without console output (nothing is printed): the name must be
/// a registered option, the value must have its registered type (integer / number / string) and
/// lie in its registered range or list, and the Set*Value call on that application must accept
/// it. Refused as well: the options of Ipopt's "Output" category (quadcert suppresses Ipopt's
/// console, and `output_file` would write outside the atomic output directory), max_iter and tol
/// (worst_case.max_iter / worst_case.tol set them), linear_solver other than mumps (the only one
/// in Debian's Ipopt), hessian_approximation other than limited-memory (no exact Hessian of the
/// NLP is provided). Each problem is named `<prefix>.ipopt.<name>` with the value and the rule.
Problems validate_ipopt_options(const IpoptOptions& options, std::string_view prefix = "worst_case");

}  // namespace quadcert::analysis
