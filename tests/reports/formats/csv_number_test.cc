// CSV numbers round-trip (reports/formats/csv_number.h): every double written by the CSV writers parses
// back (CsvTable, std::from_chars) to the identical bits. At 10 significant digits a worst-case
// knot on the class's rate bound would move off it by 1.6e-8.
#include "reports/formats/csv_number.h"

#include <gtest/gtest.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

#include "reports/formats/csv_table.h"
#include "studies/paper/fig3_csv.h"
#include "reports/formats/trajectory_csv.h"

namespace quadcert::reports {
namespace {

double parse(const std::string& s) {
  double v = 0;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  EXPECT_EQ(ec, std::errc()) << s;
  EXPECT_EQ(p, s.data() + s.size()) << s;
  return v;
}

TEST(CsvNumber, EveryDoubleRoundTripsBitForBit) {
  std::mt19937_64 rng(7);
  std::vector<double> values{0.0, -0.0, 1.0, 0.1, 1.0 / 3.0, 2.0 / 3.0 * 1e-8, std::numeric_limits<double>::max(),
                             std::numeric_limits<double>::min(), std::numeric_limits<double>::denorm_min(),
                             std::nextafter(1.0, 2.0), -std::nextafter(0.3, 0.0)};
  for (int i = 0; i < 100000; ++i) {
    double v = std::bit_cast<double>(rng());
    if (std::isfinite(v)) values.push_back(v);
    values.push_back(std::uniform_real_distribution<double>(-1, 1)(rng));
  }
  for (double v : values) {
    const double back = parse(csv_number(v));
    EXPECT_EQ(std::bit_cast<std::uint64_t>(back), std::bit_cast<std::uint64_t>(v + 0.0)) << csv_number(v);
  }
}

TEST(CsvNumber, TenDigitsWouldNotHaveRoundTripped) {
  // the failure the change fixes: a rate-bound value written at 10 digits comes back different
  const double v = 0.1 + 1.0 / 3.0 * 1e-9;
  EXPECT_NE(parse(fmt::format("{:.10g}", v)), v);
  EXPECT_EQ(parse(csv_number(v)), v);
}

TEST(CsvNumber, TrajectoryAndFig3CsvReadBackIdentically) {
  std::vector<controllers::Record> recs(3);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-2, 2);
  auto v3 = [&] { return Vec3d(u(rng), u(rng) * 1e-7, u(rng) * 1e5); };
  for (std::size_t i = 0; i < recs.size(); ++i) {
    auto& r = recs[i];
    r.t = 0.1 * static_cast<double>(i) + 1e-13;
    r.x1 = v3(); r.x2 = v3(); r.x1d = v3(); r.e1 = v3(); r.e2 = v3(); r.lambda1 = v3(); r.lambda2 = v3();
    r.x2d = v3(); r.u = v3(); r.u1 = v3(); r.d = v3(); r.dhat = v3(); r.xhat2 = v3(); r.dhat_obs = v3();
  }
  const CsvTable t = CsvTable::parse(trajectory_csv(recs), "trajectory.csv");
  ASSERT_EQ(t.rows(), recs.size());
  for (std::size_t i = 0; i < recs.size(); ++i) {
    EXPECT_EQ(t.column("t")[i], recs[i].t);
    EXPECT_EQ(t.column("phi")[i], recs[i].x1[0]);
    EXPECT_EQ(t.column("theta_d")[i], recs[i].x1d[1]);
    EXPECT_EQ(t.column("u_r")[i], recs[i].u[2]);
    EXPECT_EQ(t.column("dhat_obs_q")[i], recs[i].dhat_obs[1]);
  }
  std::vector<controllers::ScalarRecord> s(2);
  s[0] = {1.0 / 3.0, u(rng), u(rng), u(rng), u(rng)};
  s[1] = {2.0 / 3.0, u(rng), u(rng), u(rng), u(rng)};
  const CsvTable f = CsvTable::parse(studies::fig3_csv(s), "fig3.csv");
  EXPECT_EQ(f.column("t")[0], s[0].t);
  EXPECT_EQ(f.column("dhat_hom")[1], s[1].dhat_hom);
}

}  // namespace
}  // namespace quadcert::reports
