#include "analysis/sweep_design.h"

#include <fmt/format.h>

#include <boost/math/distributions/normal.hpp>
#include <cmath>
#include <random>
#include <utility>

#include "analysis/roa_sampling.h"

namespace quadcert::analysis::sweep {
namespace {

std::string trim(std::string s) {
  const auto a = s.find_first_not_of(" \t");
  const auto b = s.find_last_not_of(" \t");
  return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
}

/// Parses a finite number (the whole text); nullopt otherwise.
std::optional<double> number(const std::string& text) {
  const std::string t = trim(text);
  if (t.empty()) return std::nullopt;
  try {
    std::size_t used = 0;
    const double v = std::stod(t, &used);
    if (used != t.size() || !std::isfinite(v)) return std::nullopt;
    return v;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::size_t a = 0;
  for (;;) {
    const std::size_t b = s.find(sep, a);
    out.push_back(s.substr(a, b == std::string::npos ? std::string::npos : b - a));
    if (b == std::string::npos) return out;
    a = b + 1;
  }
}

/// "name(a,b)" → {a, b} when s has that form.
std::optional<std::vector<std::string>> call_args(const std::string& s, const std::string& name) {
  if (s.rfind(name + "(", 0) != 0 || s.back() != ')') return std::nullopt;
  return split(s.substr(name.size() + 1, s.size() - name.size() - 2), ',');
}

}  // namespace

std::string_view to_string(SpecKind k) {
  switch (k) {
    case SpecKind::kGrid: return "grid";
    case SpecKind::kLogGrid: return "log_grid";
    case SpecKind::kList: return "list";
    case SpecKind::kUniform: return "uniform";
    case SpecKind::kNormal: return "normal";
    case SpecKind::kRel: return "rel";
  }
  return "?";
}

std::string_view to_string(Sampler s) { return s == Sampler::kSobol ? "sobol" : "random"; }

void ParamSpec::resolve_nominal(double v) {
  nominal = v;
  if (kind == SpecKind::kRel) {
    lo = std::min(v * (1 - rel), v * (1 + rel));
    hi = std::max(v * (1 - rel), v * (1 + rel));
  }
}

ParamSpec parse_param(const std::string& arg, const std::string& field, Problems& problems) {
  ParamSpec p;
  const std::size_t eq = arg.find('=');
  if (eq == std::string::npos) {
    problems.push_back({field, arg, "must be PATH=SPEC, e.g. controller.C1[0]=2:8:7 or plant.J[2]=rel(±10%)"});
    return p;
  }
  p.path = trim(arg.substr(0, eq));
  p.spec = trim(arg.substr(eq + 1));
  const std::string f = field + " " + p.path;
  auto bad = [&](const std::string& why) { problems.push_back({f, p.spec, why}); };
  std::string s;
  for (char c : p.spec)
    if (c != ' ') s += c;
  if (s.empty()) {
    bad("the SPEC after '=' is empty (lo:hi:n, lo:hi:n:log, a,b,c, uniform(lo,hi), normal(mu,sigma) or rel(±x%))");
    return p;
  }
  if (auto a = call_args(s, "uniform")) {
    p.kind = SpecKind::kUniform;
    const auto lo = a->size() == 2 ? number((*a)[0]) : std::nullopt, hi = a->size() == 2 ? number((*a)[1]) : std::nullopt;
    if (!lo || !hi) return bad("uniform(lo,hi) needs two numbers"), p;
    p.lo = *lo;
    p.hi = *hi;
    if (!(p.lo < p.hi)) bad(fmt::format("uniform(lo,hi) needs lo < hi (lo = {}, hi = {})", p.lo, p.hi));
    return p;
  }
  if (auto a = call_args(s, "normal")) {
    p.kind = SpecKind::kNormal;
    const auto mu = a->size() == 2 ? number((*a)[0]) : std::nullopt, sg = a->size() == 2 ? number((*a)[1]) : std::nullopt;
    if (!mu || !sg) return bad("normal(mu,sigma) needs two numbers"), p;
    p.mu = *mu;
    p.sigma = *sg;
    if (!(p.sigma > 0)) bad(fmt::format("normal(mu,sigma) needs sigma > 0 (sigma = {})", p.sigma));
    return p;
  }
  if (auto a = call_args(s, "rel")) {
    p.kind = SpecKind::kRel;
    std::string x = a->size() == 1 ? (*a)[0] : "";
    for (const char* pm : {"±", "+-", "+/-"})
      if (x.rfind(pm, 0) == 0) x = x.substr(std::string(pm).size());
    const bool percent = !x.empty() && x.back() == '%';
    if (percent) x.pop_back();
    const auto v = percent ? number(x) : std::nullopt;
    if (!v) return bad("rel(±x%) needs a percentage, e.g. rel(±10%)"), p;
    p.rel = *v / 100.0;
    if (!(p.rel > 0 && p.rel < 1)) bad(fmt::format("rel(±x%) needs 0 < x < 100 (x = {})", *v));
    return p;
  }
  if (s.find(':') != std::string::npos) {
    const auto parts = split(s, ':');
    const bool log = parts.size() == 4 && parts[3] == "log";
    if (parts.size() != 3 && !log) return bad("a grid is lo:hi:n or lo:hi:n:log"), p;
    p.kind = log ? SpecKind::kLogGrid : SpecKind::kGrid;
    const auto lo = number(parts[0]), hi = number(parts[1]), n = number(parts[2]);
    if (!lo || !hi || !n) return bad("a grid lo:hi:n needs three numbers"), p;
    p.lo = *lo;
    p.hi = *hi;
    bool ok = true;
    if (*n != std::floor(*n) || *n < 1 || *n > kMaxPoints) {
      bad(fmt::format("n must be an integer in [1, {}] (n = {})", kMaxPoints, *n));
      ok = false;
    }
    if (p.lo > p.hi) {
      bad(fmt::format("lo must be <= hi (lo = {}, hi = {})", p.lo, p.hi));
      ok = false;
    }
    if (*n == 1 && p.lo != p.hi) {
      bad("n = 1 needs lo = hi (one value); use n >= 2 for a range");
      ok = false;
    }
    if (log && !(p.lo > 0)) {
      bad(fmt::format("a log grid needs lo > 0 (lo = {})", p.lo));
      ok = false;
    }
    if (!ok) return p;
    const long count = static_cast<long>(*n);
    for (long k = 0; k < count; ++k) {
      const double f = count == 1 ? 0.0 : static_cast<double>(k) / static_cast<double>(count - 1);
      double v = log ? std::exp(std::log(p.lo) + f * (std::log(p.hi) - std::log(p.lo))) : p.lo + f * (p.hi - p.lo);
      if (k == count - 1) v = p.hi;  // the end point exactly
      if (k == 0) v = p.lo;
      p.values.push_back(v);
    }
    return p;
  }
  p.kind = SpecKind::kList;
  for (const std::string& item : split(s, ',')) {
    const auto v = number(item);
    if (!v) return bad("a list is numbers separated by ',' ('" + item + "' is not a number)"), p;
    p.values.push_back(*v);
  }
  return p;
}

Problems DesignParams::validate(std::string_view prefix) const {
  Problems ps;
  const std::string pre(prefix);
  if (params.empty()) ps.push_back({pre + ".params", "", "must name at least one parameter (--param PATH=SPEC)"});
  bool any_dist = false;
  double grid = 1;
  for (std::size_t i = 0; i < params.size(); ++i) {
    const ParamSpec& p = params[i];
    any_dist = any_dist || !p.is_grid();
    if (p.is_grid()) grid *= static_cast<double>(std::max<std::size_t>(p.values.size(), 1));
    for (std::size_t j = 0; j < i; ++j)
      if (params[j].path == p.path) ps.push_back({pre + ".params", p.path, "is swept twice"});
  }
  if (any_dist && samples < 1)
    ps.push_back({pre + ".samples", std::to_string(samples), "must be >= 1: a distribution needs draws (--samples N)"});
  if (!any_dist && samples != 0)
    ps.push_back({pre + ".samples", std::to_string(samples), "is for distributions; every parameter here is a grid or list"});
  if (samples < 0) ps.push_back({pre + ".samples", std::to_string(samples), "must be >= 0"});
  const double total = grid * static_cast<double>(any_dist ? std::max<long>(samples, 1) : 1);
  if (total > static_cast<double>(kMaxPoints))
    ps.push_back({pre + ".params", fmt::format("{} points", total), fmt::format("a design may have at most {} points", kMaxPoints)});
  return ps;
}

Design::Design(DesignParams p) : p_(std::move(p)) {
  throw_if_any(p_.validate());
  for (std::size_t i = 0; i < p_.params.size(); ++i) {
    if (p_.params[i].is_grid()) {
      grid_index_.push_back(i);
      grid_points_ *= static_cast<long>(p_.params[i].values.size());
    } else {
      dist_index_.push_back(i);
    }
  }
  if (dist_index_.empty()) return;
  draws_ = p_.samples;
  const int dim = static_cast<int>(dist_index_.size());
  if (p_.sampler == Sampler::kSobol) {
    u_ = roa::sobol_design(static_cast<int>(draws_), dim, p_.seed);
  } else {
    std::mt19937_64 rng(p_.seed);
    u_.resize(static_cast<std::size_t>(draws_) * static_cast<std::size_t>(dim));
    // (x + 0.5) / 2^64 of a 64-bit word: uniform on (0, 1), never 0 or 1 (the normal quantile is finite)
    for (double& u : u_) u = (static_cast<double>(rng() >> 11) + 0.5) / 9007199254740992.0;
  }
}

std::string Design::kind() const {
  if (dist_index_.empty()) return "grid";
  return grid_index_.empty() ? "monte_carlo" : "grid_monte_carlo";
}

std::vector<double> Design::point(long i) const {
  std::vector<double> v(p_.params.size(), 0.0);
  long g = i / draws_;
  const long d = i % draws_;
  // mixed radix, the first grid parameter slowest
  for (auto it = grid_index_.rbegin(); it != grid_index_.rend(); ++it) {
    const ParamSpec& p = p_.params[*it];
    const long n = static_cast<long>(p.values.size());
    v[*it] = p.values[static_cast<std::size_t>(g % n)];
    g /= n;
  }
  for (std::size_t k = 0; k < dist_index_.size(); ++k) {
    const ParamSpec& p = p_.params[dist_index_[k]];
    const double u = u_[static_cast<std::size_t>(d) * dist_index_.size() + k];
    switch (p.kind) {
      case SpecKind::kUniform:
      case SpecKind::kRel: v[dist_index_[k]] = p.lo + u * (p.hi - p.lo); break;
      case SpecKind::kNormal: v[dist_index_[k]] = boost::math::quantile(boost::math::normal(p.mu, p.sigma), u); break;
      default: break;
    }
  }
  return v;
}

}  // namespace quadcert::analysis::sweep
