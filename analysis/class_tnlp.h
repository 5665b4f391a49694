// Internal to the analysis library's Ipopt solvers (includes Ipopt's headers; not for users).
#pragma once

#include <IpTNLP.hpp>

#include <Eigen/Core>

#include "analysis/disturbance_class.h"

namespace quadcert::analysis {

// The part of every Ipopt problem over the disturbance class that only the class decides: the
// variables (knots, step heights) with their bounds |c| ≤ D, and the rate rows
// −ϑΔt ≤ c_{j,i+1} − c_{j,i} ≤ ϑΔt — linear, with the constant Jacobian (+1, −1) per row.
class ClassTnlp : public Ipopt::TNLP {
 public:
  explicit ClassTnlp(const DisturbanceClass& cls) : cls_(cls) {}

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g, Ipopt::Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = cls_.size();
    m = cls_.num_constraints();
    nnz_jac_g = 2 * m;
    nnz_h_lag = 0;
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m, Ipopt::Number* g_l,
                       Ipopt::Number* g_u) override {
    const Eigen::VectorXd lo = cls_.lower(), hi = cls_.upper();
    for (Ipopt::Index i = 0; i < n; ++i) {
      x_l[i] = lo[i];
      x_u[i] = hi[i];
    }
    for (Ipopt::Index r = 0; r < m; ++r) {
      g_l[r] = -cls_.constraint_bound(r);
      g_u[r] = cls_.constraint_bound(r);
    }
    return true;
  }

  bool get_constraints_linearity(Ipopt::Index m, LinearityType* const_types) override {
    for (Ipopt::Index r = 0; r < m; ++r) const_types[r] = LINEAR;
    return true;
  }

  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Index m, Ipopt::Number* g) override {
    const Eigen::VectorXd c = cls_.constraints(Eigen::Map<const Eigen::VectorXd>(x, n));
    for (Ipopt::Index r = 0; r < m; ++r) g[r] = c[r];
    return true;
  }

  bool eval_jac_g(Ipopt::Index, const Ipopt::Number*, bool, Ipopt::Index m, Ipopt::Index, Ipopt::Index* iRow,
                  Ipopt::Index* jCol, Ipopt::Number* values) override {
    const int N = cls_.knots();
    if (values == nullptr) {
      for (Ipopt::Index r = 0; r < m; ++r) {
        const int j = r / (N - 1), i = r % (N - 1);
        iRow[2 * r] = r;
        jCol[2 * r] = cls_.knot_index(j, i + 1);
        iRow[2 * r + 1] = r;
        jCol[2 * r + 1] = cls_.knot_index(j, i);
      }
    } else {
      for (Ipopt::Index r = 0; r < m; ++r) {
        values[2 * r] = 1.0;
        values[2 * r + 1] = -1.0;
      }
    }
    return true;
  }

 protected:
  const DisturbanceClass& cls_;
};

}  // namespace quadcert::analysis
