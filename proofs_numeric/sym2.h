// Eigenvalues of a real symmetric 2×2 matrix [[a, b], [b, c]] in closed form, written to stay
// accurate when the matrix is nearly singular (the positive-definiteness tests of Theorem 2).
#pragma once

#include <cmath>

namespace quadcert::proofs {

struct Sym2 {
  double a = 0, b = 0, c = 0;  ///< [[a, b], [b, c]]
  double det() const { return a * c - b * b; }
  /// λmax = (a + c)/2 + sqrt(((a − c)/2)² + b²).
  double lambda_max() const { return 0.5 * (a + c) + std::hypot(0.5 * (a - c), b); }
  /// λmin, computed as det/λmax when λmax dominates (avoids cancellation when λmin ≈ 0).
  double lambda_min() const {
    const double hi = lambda_max();
    const double lo = 0.5 * (a + c) - std::hypot(0.5 * (a - c), b);
    if (hi > 0 && std::abs(lo) < 1e-3 * hi) return det() / hi;
    return lo;
  }
  /// Sylvester: a > 0 and det > 0.
  bool positive_definite() const { return a > 0 && det() > 0; }
};

}  // namespace quadcert::proofs
