// The settling-bound row against planted trajectories (a bound the simulation contradicts is
// graded FAILS, never VACUOUS). V1 of channel p is set directly through e1:
// V = ½ e1², e1 = sqrt(2V), e2 = 0.
#include "proofs_numeric/settling_row.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace quadcert::proofs {
namespace {

using controllers::Record;
using ::testing::HasSubstr;

// the simulated entry is a record time 0.1·i, which carries a few ulps of round-off
constexpr double kRecordTimeTol = 1e-9;

/// Records at t = 0, 0.1, …, with V1_p(t) = v(t).
template <class F>
std::vector<Record> planted(F v, double horizon) {
  std::vector<Record> out;
  for (int i = 0; i * 0.1 <= horizon + 1e-12; ++i) {
    Record r;
    const Vec3d z = Vec3d::Zero();
    r.x1 = r.x2 = r.x1d = r.e2 = r.lambda1 = r.lambda2 = r.x2d = r.u = r.u1 = r.d = r.dhat = r.xhat2 = r.dhat_obs = z;
    r.t = 0.1 * i;
    r.e1 = Vec3d(std::sqrt(2 * v(r.t)), 0, 0);
    out.push_back(r);
  }
  return out;
}

PracticalBound bound(double residual, double time) {
  PracticalBound b;
  b.applicable = true;
  b.residual = residual;
  b.time = time;
  b.time_formula = time;
  return b;
}

TEST(SettlingRow, StartInsideThenLeavingIsContradictedNotVacuous) {
  // V0 = 0.5 inside V_res = 1, so the bound claims T = 0; the run leaves (V = 4 at t = 1) and is
  // back inside for good only from t = 2: the bound is contradicted. The start inside the set
  // must not make the row VACUOUS: it FAILS.
  const auto recs = planted([](double t) { return t < 0.5 || t >= 2 ? 0.5 : 4.0; }, 5.0);
  const Check c = settling_check("T1s.settling_bound", "p", CheckForm::kSound, bound(1.0, 0.0), recs, 0, 5.0, "");
  EXPECT_FALSE(c.holds);
  EXPECT_FALSE(c.vacuous) << c.note;
  EXPECT_EQ(c.evidence, CheckEvidence::kRefuted);
  EXPECT_THAT(c.note, HasSubstr("CONTRADICTED"));
  EXPECT_NEAR(c.margin, -2.0, kRecordTimeTol);  // T − T_sim = 0 − 2 s
}

// A start inside the residual set that stays inside is the best case: the row holds (trivially, vacuous).
TEST(SettlingRow, StartInsideAndStayingInsideIsVacuousAndHolds) {
  const auto recs = planted([](double) { return 0.5; }, 5.0);
  const Check c = settling_check("T1s.settling_bound", "p", CheckForm::kSound, bound(1.0, 0.0), recs, 0, 5.0, "");
  EXPECT_TRUE(c.holds);
  EXPECT_TRUE(c.vacuous);
  EXPECT_EQ(c.evidence, CheckEvidence::kSampled);
  EXPECT_THAT(c.note, HasSubstr("VACUOUS"));
}

TEST(SettlingRow, BoundAboveTheSimulatedEntryHolds) {
  // V = 10 e^{-t}: inside V <= 1 for good from ln 10 = 2.303 s (first record after: 2.4 s).
  const auto recs = planted([](double t) { return 10 * std::exp(-t); }, 5.0);
  const Check c = settling_check("T1s.settling_bound", "p", CheckForm::kSound, bound(1.0, 3.0), recs, 0, 5.0, "");
  EXPECT_TRUE(c.holds) << c.note;
  EXPECT_FALSE(c.vacuous);
  EXPECT_NEAR(c.margin, 3.0 - 2.4, kRecordTimeTol);
  // the same run against a bound of 2 s: contradicted
  const Check d = settling_check("T1s.settling_bound", "p", CheckForm::kSound, bound(1.0, 2.0), recs, 0, 5.0, "");
  EXPECT_FALSE(d.holds);
  EXPECT_EQ(d.evidence, CheckEvidence::kRefuted);
}

TEST(SettlingRow, NeverSettlingWithinTheHorizonContradictsAShorterBound) {
  const auto recs = planted([](double) { return 4.0; }, 5.0);
  const Check c = settling_check("T1s.settling_bound", "p", CheckForm::kSound, bound(1.0, 3.0), recs, 0, 5.0, "");
  EXPECT_FALSE(c.holds);
  EXPECT_FALSE(c.vacuous);
  EXPECT_EQ(c.evidence, CheckEvidence::kRefuted);
  constexpr double kExactInputsTol = 1e-12;  // margin = T − horizon of exact inputs: round-off only
  EXPECT_NEAR(c.margin, 3.0 - 5.0, kExactInputsTol);
  const Check d = settling_check("T1s.settling_bound", "p", CheckForm::kSound, bound(1.0, 8.0), recs, 0, 5.0, "");
  EXPECT_TRUE(d.holds) << d.note;  // 8 s > the 5 s horizon: not contradicted
}

}  // namespace
}  // namespace quadcert::proofs
