// The byte strings that common/process_pool.h carries from worker processes to the parent:
// a minimal, host-format (same binary, same machine) encoding of integers, doubles, strings and
// vectors. Doubles travel as their 8 bytes, so a result decoded in the parent is bit-identical to
// the one computed in the child — what makes a parallel analysis independent of `jobs`.
#pragma once

#include <cstring>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/errors.h"

namespace quadcert::wire {

/// Appends values to a byte string.
struct Writer {
  std::string buf;
  void raw(const void* p, std::size_t n) { buf.append(static_cast<const char*>(p), n); }
  void d(double v) { raw(&v, sizeof v); }
  void l(long v) { raw(&v, sizeof v); }
  void b(bool v) { l(v ? 1 : 0); }
  void s(const std::string& v) { l(static_cast<long>(v.size())); buf += v; }
  void vec(const std::vector<double>& v) {
    l(static_cast<long>(v.size()));
    if (!v.empty()) raw(v.data(), v.size() * sizeof(double));
  }
  void vec(const Eigen::VectorXd& v) {
    l(v.size());
    if (v.size()) raw(v.data(), static_cast<std::size_t>(v.size()) * sizeof(double));
  }
};

/// Reads them back in the same order. A read past the end throws NumericalError (a worker's
/// output was truncated: a bug, or a worker that died mid-write).
struct Reader {
  const std::string& buf;
  std::size_t pos = 0;
  bool done() const { return pos >= buf.size(); }
  void raw(void* p, std::size_t n) {
    if (pos + n > buf.size() || pos + n < pos) throw NumericalError("truncated result from a worker process");
    std::memcpy(p, buf.data() + pos, n);
    pos += n;
  }
  double d() { double v; raw(&v, sizeof v); return v; }
  long l() { long v; raw(&v, sizeof v); return v; }
  bool b() { return l() != 0; }
  std::string s() {
    const auto n = count();
    std::string v(n, '\0');
    if (n) raw(v.data(), n);
    return v;
  }
  std::vector<double> vec() {
    const auto n = count();
    if (n > (buf.size() - pos) / sizeof(double)) throw NumericalError("truncated result from a worker process");
    std::vector<double> v(n);
    if (n) raw(v.data(), n * sizeof(double));
    return v;
  }
  Eigen::VectorXd evec() {
    const auto v = vec();
    return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
  }

 private:
  std::size_t count() {
    const long n = l();
    if (n < 0 || static_cast<std::size_t>(n) > buf.size() - pos) throw NumericalError("truncated result from a worker process");
    return static_cast<std::size_t>(n);
  }
};

}  // namespace quadcert::wire
