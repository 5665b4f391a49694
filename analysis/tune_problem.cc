#include "analysis/tune_problem.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "common/check.h"
#include "proofs_numeric/certificate_functions.h"
#include "proofs_numeric/theorem2.h"

namespace quadcert::analysis::tune {
namespace {

constexpr const char* kChannel[3] = {"p", "q", "r"};
constexpr int kGains = 12;
// Bounds of the certificate's own constants (not gains): wide, since they are free in the proofs.
constexpr double kConstLo = 1e-3, kConstHi = 1e3;
constexpr double kP11Lo = 1e-6, kP11Hi = 1e9;
constexpr double kR0Lo = 1e-3, kR0Hi = 1.0 - 1e-6;
constexpr double kEpigraphHi = 1e3;

const char* kGainNames[kGains] = {"C1", "C2", "C3", "C4", "K1", "K2", "K3", "K4", "b1", "A1", "A2", "k"};

double file_gain(const SmoothInputs& in, int gain, int j) {
  const controllers::FacmGains& g = in.gains;
  const Vec3d* v[kGains] = {&g.C1, &g.C2, &g.C3, &g.C4, &g.K1, &g.K2, &g.K3, &g.K4, &g.b1, &in.fdo.A1, &in.fdo.A2, &in.fdo.k};
  return (*v[gain])[j];
}

/// A constant of the scalar type of `like`: for AD, a zero derivative vector of like's size
/// (Eigen's AutoDiffScalar does not combine an empty derivative vector with a sized one in every
/// operation).
template <class T>
T constant(double v, const T&) {
  return T(v);
}
template <>
AD constant<AD>(double v, const AD& like) {
  return AD(v, Eigen::VectorXd::Zero(like.derivatives().size()));
}

}  // namespace

std::optional<GainSlot> gain_slot(const std::string& path) {
  std::string rest;
  bool observer = false;
  if (path.rfind("controller.", 0) == 0) {
    rest = path.substr(11);
  } else if (path.rfind("observer.", 0) == 0) {
    rest = path.substr(9);
    observer = true;
  } else {
    return std::nullopt;
  }
  int channel = -1;
  if (const auto b = rest.find('['); b != std::string::npos) {
    if (rest.size() != b + 3 || rest[b + 2] != ']' || rest[b + 1] < '0' || rest[b + 1] > '2') return std::nullopt;
    channel = rest[b + 1] - '0';
    rest = rest.substr(0, b);
  }
  for (int i = 0; i < kGains; ++i) {
    if (rest != kGainNames[i] || (i >= 9) != observer) continue;
    return GainSlot{static_cast<GainSlot::Gain>(i), channel};
  }
  return std::nullopt;
}

struct CertificateProblem::Functor {
  const CertificateProblem* self;
  template <class T>
  void operator()(const std::vector<T>& y, T& f, std::vector<T>& g) const {
    std::vector<T> raw, z2;
    self->rows<T>(y, raw, z2);
    const T& t = y[static_cast<std::size_t>(self->t_index_)];
    const bool res = self->in_.objective == TuneObjective::kResidual;
    for (std::size_t i = 0; i < raw.size(); ++i)
      g[i] = raw[i] / self->scale_[i] - (res ? constant(self->in_.margin, t) : t);
    if (res)
      for (std::size_t j = 0; j < z2.size(); ++j) g[raw.size() + j] = t - z2[j] / self->z2_scale_;
    f = res ? T(t) : T(-t);  // t carries the full derivative vector
  }
};
CertificateProblem::CertificateProblem(SmoothInputs in) : in_(std::move(in)) {
  QUADCERT_DEMAND(in_.objective != TuneObjective::kIse, "the ISE objective is simulated, not smooth");
  for (const TuneVariable& v : in_.variables) {
    if (gain_slot(v.path)) {
      var_of_slot_.push_back(n_++);
    } else {
      var_of_slot_.push_back(-1);
      fixed_.push_back(v.path);
    }
  }
  if (in_.t1) {
    first_t1_ = n_;
    n_ += 8;
  }
  if (in_.t2) {
    first_t2_ = n_;
    n_ += 6;
  }
  t_index_ = n_++;

  for (int j = 0; j < 3 && in_.t1; ++j)
    for (const char* e : {"T1s.h1[{}].e1", "T1s.h1[{}].e2", "T1s.h2[{}].e1", "T1s.h2[{}].e2"}) {
      std::string s(e);
      s.replace(s.find("{}"), 2, kChannel[j]);
      names_.push_back(s);
    }
  for (int j = 0; j < 3 && in_.t2; ++j) {
    const std::string ch = kChannel[j];
    names_.push_back("T2s.P[" + ch + "]");
    for (const char* e : {"(+,r0)", "(+,1)", "(-,r0)", "(-,1)"}) names_.push_back("T2s.Pi[" + ch + "]." + e);
  }
  const int rows_count = static_cast<int>(names_.size());
  const bool residual = in_.objective == TuneObjective::kResidual;
  m_ = rows_count + (residual && in_.t2 ? 3 : 0);

  std::vector<double> lo(static_cast<std::size_t>(n_)), hi(static_cast<std::size_t>(n_));
  y_file_.assign(static_cast<std::size_t>(n_), 0.0);
  for (std::size_t v = 0; v < in_.variables.size(); ++v) {
    const int i = var_of_slot_[v];
    if (i < 0) continue;
    const auto si = static_cast<std::size_t>(i);
    lo[si] = std::log(in_.variables[v].lo);
    hi[si] = std::log(in_.variables[v].hi);
    y_file_[si] = std::log(in_.variables[v].file_value);
  }
  if (in_.t1)
    for (int c = 0; c < 8; ++c) {
      const auto si = static_cast<std::size_t>(first_t1_ + c);
      lo[si] = std::log(kConstLo);
      hi[si] = std::log(kConstHi);
      y_file_[si] = 0.0;  // the printed constants: every ω and d3x is 1
    }
  if (in_.t2)
    for (int j = 0; j < 3; ++j) {
      const proofs::T2Channel c{in_.fdo.A1[j], in_.fdo.A2[j], in_.fdo.k[j], in_.vartheta[j]};
      const proofs::T2Sound so = proofs::t2_optimise_sound(c, in_.p11_min, in_.p11_max_factor * c.a1 * c.a1);
      const auto ip = static_cast<std::size_t>(first_t2_ + 2 * j), ir = ip + 1;
      lo[ip] = std::log(kP11Lo);
      hi[ip] = std::log(kP11Hi);
      lo[ir] = kR0Lo;
      hi[ir] = kR0Hi;
      y_file_[ip] = std::log(so.ok ? so.P11 : c.a1 * c.a1);
      y_file_[ir] = so.ok ? std::clamp(so.r0, kR0Lo, kR0Hi) : 0.5;
    }

  // scales at the file's point
  {
    std::vector<double> g, z2;
    rows<double>(y_file_, g, z2);
    scale_.resize(g.size());
    for (std::size_t i = 0; i < g.size(); ++i) scale_[i] = std::isfinite(g[i]) ? std::max(1.0, std::abs(g[i])) : 1.0;
    double zmax = 0;
    for (double z : z2) zmax = std::isfinite(z) ? std::max(zmax, z) : zmax;
    z2_scale_ = zmax > 0 ? zmax : 1.0;
  }
  const auto st = static_cast<std::size_t>(t_index_);
  if (residual) {
    lo[st] = 0.0;
    hi[st] = kEpigraphHi;
  } else {
    lo[st] = in_.margin;
    hi[st] = kEpigraphHi;
  }
  {
    std::vector<double> g, z2;
    rows<double>(y_file_, g, z2);
    double v = residual ? 0.0 : kEpigraphHi;
    for (std::size_t i = 0; i < g.size() && !residual; ++i) v = std::min(v, g[i] / scale_[i]);
    for (double z : z2) v = residual ? std::max(v, z / z2_scale_) : v;
    y_file_[st] = std::clamp(std::isfinite(v) ? v : lo[st], lo[st], hi[st]);
  }

  std::vector<std::string> names = names_;
  if (residual && in_.t2)
    for (int j = 0; j < 3; ++j) names.push_back(std::string("residual[") + kChannel[j] + "]");

  problem_ = make_problem(n_, m_, lo, hi, names, Functor{this});
}

template <class T>
void CertificateProblem::rows(const std::vector<T>& y, std::vector<T>& g, std::vector<T>& z2) const {
  using std::exp;
  // gains[gain][channel] as T: the file's value unless a free variable sets it
  std::array<std::array<T, 3>, kGains> G;
  for (int i = 0; i < kGains; ++i)
    for (int j = 0; j < 3; ++j)
      G[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] = constant(file_gain(in_, i, j), y.front());
  for (std::size_t v = 0; v < in_.variables.size(); ++v) {
    const int i = var_of_slot_[v];
    if (i < 0) continue;
    const GainSlot s = *gain_slot(in_.variables[v].path);
    const T val = exp(y[static_cast<std::size_t>(i)]);
    for (int j = 0; j < 3; ++j)
      if (s.channel < 0 || s.channel == j) G[static_cast<std::size_t>(s.gain)][static_cast<std::size_t>(j)] = val;
  }
  auto gain = [&](GainSlot::Gain k, int j) -> const T& { return G[static_cast<std::size_t>(k)][static_cast<std::size_t>(j)]; };
  g.clear();
  z2.clear();
  using GS = GainSlot::Gain;
  if (in_.t1) {
    proofs::smooth::T1ConstantsT<T> k;
    T* c[8] = {&k.w1, &k.wb, &k.w3, &k.wc, &k.wl, &k.wz, &k.d31, &k.d32};
    for (int i = 0; i < 8; ++i) *c[i] = exp(y[static_cast<std::size_t>(first_t1_ + i)]);
    for (int j = 0; j < 3; ++j) {
      const proofs::smooth::ChannelGainsT<T> cg{gain(GS::C1, j), gain(GS::C2, j), gain(GS::C3, j),
                                                gain(GS::C4, j), gain(GS::K1, j), gain(GS::K2, j),
                                                gain(GS::K3, j), gain(GS::K4, j), gain(GS::b1, j)};
      const auto e = proofs::smooth::t1s_entries(cg, in_.gains.m, in_.gains.n, k, in_.a, in_.with_z);
      for (const T& v : e) g.push_back(v);
    }
  }
  if (in_.t2)
    for (int j = 0; j < 3; ++j) {
      const T P11 = exp(y[static_cast<std::size_t>(first_t2_ + 2 * j)]);
      const T& r0 = y[static_cast<std::size_t>(first_t2_ + 2 * j + 1)];
      const T &a1 = gain(GS::A1, j), &a2 = gain(GS::A2, j), &kk = gain(GS::k, j);
      g.push_back(proofs::smooth::t2s_det_P(a1, P11));
      for (const T& v : proofs::smooth::t2s_pi_lambda_mins(a1, a2, in_.vartheta[j], P11, r0)) g.push_back(v);
      z2.push_back(proofs::smooth::t2s_ultimate_bound(a1, a2, kk, in_.vartheta[j], P11, r0, constant(0.0, y.front())).z2_bound);
    }
}

std::vector<double> CertificateProblem::gains_of(const std::vector<double>& y) const {
  std::vector<double> out;
  for (std::size_t v = 0; v < in_.variables.size(); ++v) {
    const int i = var_of_slot_[v];
    // exp(ln hi) may round above hi: clamped, so a gain at its bound is inside it in the tuned file
    const TuneVariable& tv = in_.variables[v];
    out.push_back(i < 0 ? tv.file_value : std::clamp(std::exp(y[static_cast<std::size_t>(i)]), tv.lo, tv.hi));
  }
  return out;
}

std::vector<double> CertificateProblem::toward_file(const std::vector<double>& y, double tau) const {
  std::vector<double> out(y.size());
  for (std::size_t i = 0; i < y.size(); ++i) out[i] = y_file_[i] + tau * (y[i] - y_file_[i]);
  return out;
}

std::vector<std::pair<std::string, double>> CertificateProblem::margins_at(const std::vector<double>& y) const {
  std::vector<double> g, z2;
  rows<double>(y, g, z2);
  std::vector<std::pair<std::string, double>> out;
  for (std::size_t i = 0; i < g.size(); ++i) out.emplace_back(names_[i], g[i] / scale_[i]);
  return out;
}

double CertificateProblem::objective_at(const std::vector<double>& y) const {
  std::vector<double> g, z2;
  rows<double>(y, g, z2);
  if (in_.objective == TuneObjective::kResidual) {
    double v = 0;
    for (double z : z2) v = std::isfinite(z) ? std::max(v, z) : std::numeric_limits<double>::quiet_NaN();
    return v;
  }
  double v = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < g.size(); ++i) v = std::min(v, g[i] / scale_[i]);
  return v;
}

}  // namespace quadcert::analysis::tune
