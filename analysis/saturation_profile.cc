#include "analysis/saturation_profile.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace quadcert::analysis {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}

SaturationProfiler::SaturationProfiler(const Vec3d& u_max) : u_max_(u_max) {
  for (auto& c : acc_.channel) {
    c.first_entry = kNaN;
    c.time_to_leave = kNaN;
  }
}

bool SaturationProfiler::on_step(const controllers::StepSample& s) {
  const double t = s.t;
  for (int j = 0; j < 3; ++j) {
    const auto jj = static_cast<std::size_t>(j);
    ChannelSaturation& c = acc_.channel[jj];
    const double au = std::abs(s.sig->u[j]);
    const double g = au - u_max_[j];
    const bool sat = g > 0;
    c.peak_u_ratio = std::max(c.peak_u_ratio, au / u_max_[j]);
    c.peak_lambda1 = std::max(c.peak_lambda1, std::abs((*s.x)[static_cast<std::size_t>(controllers::slot::kLambda1 + j)]));
    c.peak_lambda2 = std::max(c.peak_lambda2, std::abs((*s.x)[static_cast<std::size_t>(controllers::slot::kLambda2 + j)]));
    if (first_) {
      if (sat) {
        episode_start_[jj] = t;
        c.first_entry = t;
        c.episodes = 1;
      }
    } else {
      const double dt = t - t_prev_;
      const double ga = g_prev_[jj];
      // crossing by linear interpolation of g (dt = 0 at a sample instant: exact)
      const double tc = (dt > 0 && ga != g) ? t_prev_ + dt * ga / (ga - g) : t;
      if (sat_prev_[jj] && sat) {
        c.time_saturated += dt;
      } else if (!sat_prev_[jj] && sat) {
        c.time_saturated += t - tc;
        episode_start_[jj] = tc;
        if (c.episodes == 0) c.first_entry = tc;
        ++c.episodes;
      } else if (sat_prev_[jj] && !sat) {
        c.time_saturated += tc - t_prev_;
        const double len = tc - episode_start_[jj];
        c.longest_episode = std::max(c.longest_episode, len);
        if (c.episodes == 1 && std::isnan(c.time_to_leave)) c.time_to_leave = len;
      }
    }
    g_prev_[jj] = g;
    sat_prev_[jj] = sat;
  }
  t_prev_ = t;
  first_ = false;
  ++acc_.samples;
  acc_.t_end = t;
  return true;
}

SaturationProfile SaturationProfiler::profile() const {
  SaturationProfile out = acc_;
  for (std::size_t j = 0; j < 3; ++j) {
    out.channel[j].saturated_at_end = !first_ && sat_prev_[j];
    if (out.channel[j].saturated_at_end)
      out.channel[j].longest_episode = std::max(out.channel[j].longest_episode, t_prev_ - episode_start_[j]);
  }
  return out;
}

SaturationRun saturation_profile(const controllers::ClosedLoopParams& p, const controllers::SimulationParams& s) {
  SaturationProfiler prof(p.plant.u_max);
  const auto res = controllers::simulate(p, s, &prof);
  return {prof.profile(), res.ok, res.message};
}

}  // namespace quadcert::analysis
