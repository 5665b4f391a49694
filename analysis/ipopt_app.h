// Internal to the analysis library's Ipopt solvers (includes Ipopt's headers; not for users):
// a silent Ipopt application and the user options applied to it (analysis/ipopt_options.h
// validates them as input).
#pragma once

#include <IpIpoptApplication.hpp>

#include <string>

#include "analysis/ipopt_options.h"

namespace quadcert::analysis::ipopt_app {

/// An Ipopt application that prints nothing: no console journal at all (print_level only takes
/// effect in Initialize(), while OptionsList reports a rejected Set*Value — "Tried to set Option:
/// ..." — through the application's journalist at once, on stdout).
Ipopt::SmartPtr<Ipopt::IpoptApplication> quiet_app();

/// Checks one user option against the registry of `app` and sets it there (with its registered
/// type). Returns "" or the rule it breaks.
std::string set_user_option(Ipopt::IpoptApplication& app, const std::string& name, const std::string& value);

/// Applies the user's options after the built-in ones; returns " name=value (rule)" per rejection
/// (validate_ipopt_options() has refused them already: this is the belt to its braces).
std::string apply_user_options(Ipopt::IpoptApplication& app, const IpoptOptions& opts);

}  // namespace quadcert::analysis::ipopt_app
