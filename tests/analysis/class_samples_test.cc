// analysis/class_samples.h: the structured members lie in the class (bounds and rate rows, up to
// round-off 1e-12), each family reaches the rate limit ϑ somewhere (they are the "at the rate
// limit" members of the class), all 8 sign patterns appear, and class_sample() is a pure
// function of (seed, stream, i).
#include "analysis/class_samples.h"

#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>

namespace quadcert::analysis {
namespace {

DisturbanceClass make_class() {
  DisturbanceClassParams p;
  p.knots = 50;
  p.bound = Vec3d(10.0, 5.0, 2.0);  // different per channel: each channel uses its own D_j, ϑ_j
  p.rate = Vec3d(6.283185307179586, 3.0, 1.0);
  return DisturbanceClass(p, 0.0, 10.0, 10.0 / 49.0 / 200.0);
}

TEST(StructuredMembers, AreInTheClassAndReachTheRateLimit) {
  const DisturbanceClass cls = make_class();
  const double dt = cls.knot_spacing();
  std::map<std::string, double> max_rate_frac;  // family → max over members of max_i |Δc|/(ϑΔt)
  std::set<std::string> patterns;
  ASSERT_EQ(structured_count(), 416);
  for (int m = 0; m < structured_count(); ++m) {
    const StructuredMember s = structured_member(cls, m);
    EXPECT_STREQ(s.family, structured_family(m));
    EXPECT_LE(cls.max_violation(s.z), 1e-12) << "member " << m << " (" << s.family << ")";
    std::string pattern;
    for (int j = 0; j < 3; ++j) {
      double frac = 0, sum = 0;
      for (int i = 0; i + 1 < cls.knots(); ++i) {
        frac = std::max(frac, std::abs(s.z[cls.knot_index(j, i + 1)] - s.z[cls.knot_index(j, i)]) / (cls.params().rate[j] * dt));
        sum += s.z[cls.knot_index(j, i)];
      }
      max_rate_frac[s.family] = std::max(max_rate_frac[s.family], frac);
      pattern += s.z[cls.knot_index(j, 0)] > 0 || (s.z[cls.knot_index(j, 0)] == 0 && sum > 0) ? '+' : '-';
    }
    patterns.insert(pattern);
  }
  for (const auto& [family, frac] : max_rate_frac) EXPECT_GT(frac, 0.95) << family;  // at (or next to) the limit
  EXPECT_EQ(max_rate_frac.size(), 4u);
  EXPECT_EQ(patterns.size(), 8u);
}

TEST(ClassSamples, DependOnSeedStreamAndIndexOnly) {
  const DisturbanceClass cls = make_class();
  const Eigen::VectorXd a = class_sample(cls, 3, kStartStream, 5);
  (void)class_sample(cls, 3, kStartStream, 4);  // drawing another sample in between changes nothing
  EXPECT_EQ(class_sample(cls, 3, kStartStream, 5), a);
  EXPECT_NE(class_sample(cls, 3, kRandomStream, 5), a);
  EXPECT_NE(class_sample(cls, 4, kStartStream, 5), a);
  EXPECT_STREQ(class_sample_kind(4), "bang_bang");
  EXPECT_STREQ(class_sample_kind(5), "random_walk");
}

}  // namespace
}  // namespace quadcert::analysis
