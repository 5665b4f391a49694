#include "analysis/ipopt_options.h"

#include <IpIpoptApplication.hpp>
#include <IpRegOptions.hpp>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "analysis/ipopt_app.h"
#include "common/validate.h"

namespace quadcert::analysis {
namespace {

// Parses the whole text as an integer / a finite number.
bool parse_int(const std::string& v, long& out) {
  if (v.empty()) return false;
  char* end = nullptr;
  errno = 0;
  out = std::strtol(v.c_str(), &end, 10);
  return *end == '\0' && errno == 0 && out >= std::numeric_limits<int>::min() && out <= std::numeric_limits<int>::max();
}
bool parse_number(const std::string& v, double& out) {
  if (v.empty()) return false;
  char* end = nullptr;
  out = std::strtod(v.c_str(), &end);
  return *end == '\0' && std::isfinite(out);
}

std::string bound_text(const Ipopt::RegisteredOption& o) {
  const bool num = o.Type() == Ipopt::OT_Number;
  std::string lo = "-inf", hi = "+inf", l = "[", r = "]";
  if (o.HasLower()) {
    lo = num ? format_value(o.LowerNumber()) : std::to_string(o.LowerInteger());
    if (num && o.LowerStrict()) l = "(";
  } else {
    l = "(";
  }
  if (o.HasUpper()) {
    hi = num ? format_value(o.UpperNumber()) : std::to_string(o.UpperInteger());
    if (num && o.UpperStrict()) r = ")";
  } else {
    r = ")";
  }
  return l + lo + ", " + hi + r;
}

}  // namespace

namespace ipopt_app {

Ipopt::SmartPtr<Ipopt::IpoptApplication> quiet_app() {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = new Ipopt::IpoptApplication(/*create_console_out=*/false);
  app->Options()->SetIntegerValue("print_level", 0);
  return app;
}

std::string set_user_option(Ipopt::IpoptApplication& app, const std::string& name, const std::string& value) {
  const Ipopt::SmartPtr<const Ipopt::RegisteredOption> o = app.RegOptions()->GetOption(name);
  if (!Ipopt::IsValid(o)) return "is not an Ipopt option (Ipopt 3.11 has no option of this name)";
  if (o->RegisteringCategory() == "Output" || name == "sb")
    return "is an Ipopt output option: quadcert suppresses Ipopt's output (nothing on stdout), so it cannot be honoured";
  if (name == "max_iter" || name == "tol")
    return "is set by worst_case." + name + " (per start: Ipopt iterations for method nlp, SLP iterations for slp); set that instead";
  if (name == "linear_solver" && value != "mumps") return "must be mumps (the only linear solver in Debian's Ipopt build)";
  if (name == "hessian_approximation" && value != "limited-memory")
    return "must be limited-memory (the worst-case NLP provides no exact Hessian)";
  switch (o->Type()) {
    case Ipopt::OT_Integer: {
      long v = 0;
      if (!parse_int(value, v)) return "must be an integer (Ipopt registers it as an integer option)";
      if (!o->IsValidIntegerSetting(static_cast<Ipopt::Index>(v))) return "must be an integer in " + bound_text(*o);
      if (!app.Options()->SetIntegerValue(name, static_cast<Ipopt::Index>(v))) return "was rejected by Ipopt's SetIntegerValue";
      return "";
    }
    case Ipopt::OT_Number: {
      double v = 0;
      if (!parse_number(value, v)) return "must be a finite number (Ipopt registers it as a numeric option)";
      if (!o->IsValidNumberSetting(v)) return "must be a number in " + bound_text(*o);
      if (!app.Options()->SetNumericValue(name, v)) return "was rejected by Ipopt's SetNumericValue";
      return "";
    }
    case Ipopt::OT_String: {
      if (!o->IsValidStringSetting(value)) {
        std::string list;
        for (const auto& e : o->GetValidStrings()) list += (list.empty() ? "" : ", ") + e.value_;
        return "must be one of: " + list;
      }
      if (!app.Options()->SetStringValue(name, value)) return "was rejected by Ipopt's SetStringValue";
      return "";
    }
    default: return "has a type Ipopt does not document";
  }
}

std::string apply_user_options(Ipopt::IpoptApplication& app, const std::vector<std::pair<std::string, std::string>>& opts) {
  std::string bad;
  for (const auto& [k, v] : opts)
    if (const std::string rule = set_user_option(app, k, v); !rule.empty()) bad += " " + k + "=" + v + " (" + rule + ")";
  return bad;
}

}  // namespace ipopt_app

std::string ipopt_status_name(int status) {
  using namespace Ipopt;
  switch (static_cast<ApplicationReturnStatus>(status)) {
    case Solve_Succeeded: return "Solve_Succeeded";
    case Solved_To_Acceptable_Level: return "Solved_To_Acceptable_Level";
    case Infeasible_Problem_Detected: return "Infeasible_Problem_Detected";
    case Search_Direction_Becomes_Too_Small: return "Search_Direction_Becomes_Too_Small";
    case Diverging_Iterates: return "Diverging_Iterates";
    case User_Requested_Stop: return "User_Requested_Stop";
    case Feasible_Point_Found: return "Feasible_Point_Found";
    case Maximum_Iterations_Exceeded: return "Maximum_Iterations_Exceeded";
    case Restoration_Failed: return "Restoration_Failed";
    case Error_In_Step_Computation: return "Error_In_Step_Computation";
    case Maximum_CpuTime_Exceeded: return "Maximum_CpuTime_Exceeded";
    case Not_Enough_Degrees_Of_Freedom: return "Not_Enough_Degrees_Of_Freedom";
    case Invalid_Problem_Definition: return "Invalid_Problem_Definition";
    case Invalid_Option: return "Invalid_Option";
    case Invalid_Number_Detected: return "Invalid_Number_Detected";
    case Unrecoverable_Exception: return "Unrecoverable_Exception";
    case NonIpopt_Exception_Thrown: return "NonIpopt_Exception_Thrown";
    case Insufficient_Memory: return "Insufficient_Memory";
    case Internal_Error: return "Internal_Error";
  }
  return "Unknown_Status_" + std::to_string(status);
}

std::string ipopt_status_message(int status) {
  using namespace Ipopt;
  switch (static_cast<ApplicationReturnStatus>(status)) {
    case Solve_Succeeded: return "Ipopt converged to a local optimum within its tolerance.";
    case Solved_To_Acceptable_Level:
      return "Ipopt stopped at a point that meets its relaxed (acceptable) tolerances, not the strict ones.";
    case Infeasible_Problem_Detected:
      return "Ipopt found the constraints locally infeasible (should not happen: the class is never empty); the point is not an optimum.";
    case Search_Direction_Becomes_Too_Small:
      return "Ipopt stopped because its search direction became too small to make progress; the point may not be an optimum.";
    case Diverging_Iterates: return "Ipopt's iterates diverged; the point is not an optimum.";
    case User_Requested_Stop: return "The search stopped Ipopt from its callback (e.g. on an interrupt); the point is not an optimum.";
    case Feasible_Point_Found: return "Ipopt found a feasible point only (square problem); the point is not an optimum.";
    case Maximum_Iterations_Exceeded:
      return "Ipopt reached its iteration limit (worst_case.max_iter) before converging; the point is not an optimum.";
    case Restoration_Failed: return "Ipopt's feasibility restoration phase failed; the point is not an optimum.";
    case Error_In_Step_Computation:
      return "Ipopt could not compute a step (singular or ill-conditioned KKT system); the point is not an optimum.";
    case Maximum_CpuTime_Exceeded:
      return "Ipopt reached its CPU-time limit (max_cpu_time) before converging; the point is not an optimum.";
    case Not_Enough_Degrees_Of_Freedom: return "Ipopt refused the problem: it has fewer degrees of freedom than constraints.";
    case Invalid_Problem_Definition: return "Ipopt refused the problem definition (bounds or structure).";
    case Invalid_Option: return "Ipopt refused an option setting.";
    case Invalid_Number_Detected:
      return "Ipopt stopped on a NaN or infinity in the objective or its gradient (the simulation failed there).";
    case Unrecoverable_Exception: return "Ipopt stopped on an unrecoverable internal exception.";
    case NonIpopt_Exception_Thrown: return "Ipopt stopped on an exception thrown by the evaluation code.";
    case Insufficient_Memory: return "Ipopt ran out of memory.";
    case Internal_Error: return "Ipopt stopped on an internal error.";
  }
  return "Ipopt returned an undocumented status " + std::to_string(status) + ".";
}

bool ipopt_status_succeeded(int status) {
  return status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level;
}

Problems validate_ipopt_options(const IpoptOptions& options, std::string_view prefix) {
  Problems out;
  if (options.empty()) return out;
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = ipopt_app::quiet_app();
  const std::string base = join_field(prefix, "ipopt");
  for (const auto& [k, v] : options)
    if (const std::string rule = ipopt_app::set_user_option(*app, k, v); !rule.empty()) out.push_back({base + "." + k, v, rule});
  return out;
}

}  // namespace quadcert::analysis
