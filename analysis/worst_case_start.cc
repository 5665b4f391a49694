#include "analysis/worst_case_start.h"

#include <cstdlib>

#include "common/wire.h"

namespace quadcert::analysis {

using wire::Reader;
using wire::Writer;

std::string encode_start(const StartResult& r) {
  Writer w;
  w.l(r.index); w.s(r.kind); w.l(r.sample); w.l(r.ok ? 1 : 0); w.s(r.status); w.l(r.iterations); w.l(r.simulations);
  w.l(r.gradients); w.d(r.start_exact); w.d(r.exact); w.d(r.smooth); w.d(r.sim_seconds); w.d(r.grad_seconds);
  w.d(r.wall_s); w.vec(r.z); w.vec(r.progress); w.d(r.target_time); w.l(r.target_channel);
  w.l(r.succeeded ? 1 : 0); w.s(r.status_message);
  return w.buf;
}
StartResult decode_start(const std::string& b) {
  Reader rd{b};
  StartResult r;
  r.index = static_cast<int>(rd.l()); r.kind = rd.s(); r.sample = rd.l(); r.ok = rd.l() != 0; r.status = rd.s();
  r.iterations = static_cast<int>(rd.l()); r.simulations = rd.l(); r.gradients = rd.l(); r.start_exact = rd.d();
  r.exact = rd.d(); r.smooth = rd.d(); r.sim_seconds = rd.d(); r.grad_seconds = rd.d(); r.wall_s = rd.d();
  r.z = rd.evec(); r.progress = rd.vec(); r.target_time = rd.d(); r.target_channel = static_cast<int>(rd.l());
  r.succeeded = rd.l() != 0; r.status_message = rd.s();
  return r;
}

}  // namespace quadcert::analysis
