// The only translation unit with CGAL (docs: DEPENDENCIES.md, ~17 s and ~1 GB to compile).
#include "analysis/attainable_moments.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>

#include <algorithm>
#include <cmath>
#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <limits>

#include "common/validate.h"

namespace quadcert::analysis {

namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
}  // namespace

Problems MotorsParams::validate(std::string_view prefix) const {
  Problems out;
  if (mixer != "quad_x" && mixer != "quad_plus")
    out.push_back({join_field(prefix, "mixer"), mixer, "must be one of quad_x, quad_plus"});
  check_positive(out, join_field(prefix, "arm_length"), arm_length);
  check_nonnegative(out, join_field(prefix, "yaw_coefficient"), yaw_coefficient);
  check_nonnegative(out, join_field(prefix, "thrust_min"), thrust_min);
  check_positive(out, join_field(prefix, "thrust_max"), thrust_max);
  if (std::isfinite(thrust_min) && std::isfinite(thrust_max) && thrust_min >= thrust_max)
    out.push_back({join_field(prefix, "thrust_min"), format_value(thrust_min),
                   "must be < thrust_max = " + format_value(thrust_max)});
  check_positive(out, join_field(prefix, "mass"), mass);
  check_positive(out, join_field(prefix, "gravity"), gravity);
  const double h = mass * gravity;
  if (std::isfinite(h) && h > 0 && std::isfinite(thrust_max) && std::isfinite(thrust_min) &&
      !(h > 4 * thrust_min && h < 4 * thrust_max))
    out.push_back({join_field(prefix, "mass"), format_value(mass),
                   "hover thrust m g = " + format_value(h) + " N must lie strictly inside [4 thrust_min, 4 thrust_max] = [" +
                       format_value(4 * thrust_min) + ", " + format_value(4 * thrust_max) + "] N"});
  return out;
}

Eigen::Matrix<double, 3, 4> torque_map(const MotorsParams& m) {
  std::array<double, 4> x{}, y{};
  const std::array<double, 4> s{1.0, 1.0, -1.0, -1.0};
  if (m.mixer == "quad_x") {
    const double a = m.arm_length / std::sqrt(2.0);
    x = {a, -a, a, -a};
    y = {a, -a, -a, a};
  } else if (m.mixer == "quad_plus") {
    x = {m.arm_length, -m.arm_length, 0.0, 0.0};
    y = {0.0, 0.0, m.arm_length, -m.arm_length};
  } else {
    throw InputError("motors.mixer", m.mixer, "must be one of quad_x, quad_plus");
  }
  Eigen::Matrix<double, 3, 4> M;
  for (int i = 0; i < 4; ++i) {
    const auto ii = static_cast<std::size_t>(i);
    M(0, i) = -y[ii];
    M(1, i) = x[ii];
    M(2, i) = -s[ii] * m.yaw_coefficient;
  }
  return M;
}

AttainableSet attainable_moments(const MotorsParams& m, const Vec3d& u_max) {
  throw_if_any(m.validate());
  const Eigen::Matrix<double, 3, 4> M = torque_map(m);
  AttainableSet out;
  out.hover_thrust = m.mass * m.gravity;
  // vertices of the slice: three thrusts at a bound, the fourth from the collective
  std::vector<Point> pts;
  for (int f = 0; f < 4; ++f)
    for (int bits = 0; bits < 8; ++bits) {
      Eigen::Vector4d T;
      double sum = 0;
      int b = 0;
      for (int i = 0; i < 4; ++i) {
        if (i == f) continue;
        T[i] = (bits >> b++) & 1 ? m.thrust_max : m.thrust_min;
        sum += T[i];
      }
      T[f] = out.hover_thrust - sum;
      const double tol = 1e-12 * m.thrust_max;
      if (T[f] < m.thrust_min - tol || T[f] > m.thrust_max + tol) continue;
      T[f] = std::clamp(T[f], m.thrust_min, m.thrust_max);
      const Vec3d tau = M * T;
      pts.emplace_back(tau[0], tau[1], tau[2]);
    }
  // 3-dimensional? (the smallest singular value of the centred point cloud)
  bool full = pts.size() >= 4;
  if (full) {
    Eigen::MatrixXd P(static_cast<Eigen::Index>(pts.size()), 3);
    for (std::size_t i = 0; i < pts.size(); ++i) P.row(static_cast<Eigen::Index>(i)) << pts[i].x(), pts[i].y(), pts[i].z();
    P.rowwise() -= P.colwise().mean();
    const Eigen::Vector3d sv = Eigen::JacobiSVD<Eigen::MatrixXd>(P).singularValues();
    full = sv[2] > 1e-9 * sv[0];
  }
  if (!full) throw NumericalError("the attainable moment set at hover is not 3-dimensional (hover at a thrust bound?)");
  Mesh mesh;
  CGAL::convex_hull_3(pts.begin(), pts.end(), mesh);
  if (mesh.number_of_faces() < 4) throw NumericalError("the attainable moment set at hover is not 3-dimensional");
  out.volume = CGAL::Polygon_mesh_processing::volume(mesh);
  for (auto v : mesh.vertices()) {
    const Point& p = mesh.point(v);
    out.vertices.emplace_back(p.x(), p.y(), p.z());
  }
  Vec3d centroid = Vec3d::Zero();
  for (const auto& v : out.vertices) centroid += v;
  centroid /= static_cast<double>(out.vertices.size());
  for (auto f : mesh.faces()) {
    std::array<Vec3d, 3> q;
    int k = 0;
    for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) {
      const Point& p = mesh.point(v);
      if (k < 3) q[static_cast<std::size_t>(k)] = Vec3d(p.x(), p.y(), p.z());
      ++k;
    }
    Vec3d n = (q[1] - q[0]).cross(q[2] - q[0]);
    const double len = n.norm();
    if (!(len > 0)) continue;
    n /= len;
    double off = n.dot(q[0]);
    if (n.dot(centroid) > off) {  // orient outward
      n = -n;
      off = -off;
    }
    out.facets.push_back({n, off});
  }
  constexpr double kInf = std::numeric_limits<double>::infinity();
  out.box_scale = out.cube_half_side = kInf;
  out.axis_reach = Vec3d::Constant(kInf);
  for (const auto& f : out.facets) {
    out.box_scale = std::min(out.box_scale, f.offset / f.normal.cwiseAbs().dot(u_max));
    out.cube_half_side = std::min(out.cube_half_side, f.offset / f.normal.cwiseAbs().sum());
    for (int j = 0; j < 3; ++j)
      if (std::abs(f.normal[j]) > 1e-12) out.axis_reach[j] = std::min(out.axis_reach[j], f.offset / std::abs(f.normal[j]));
  }
  return out;
}

double signed_distance(const AttainableSet& a, const Vec3d& tau) {
  double d = std::numeric_limits<double>::infinity();
  for (const auto& f : a.facets) d = std::min(d, f.offset - f.normal.dot(tau));
  return d;
}

TorqueDistance torque_distance(const AttainableSet& a, const std::vector<controllers::Record>& records) {
  TorqueDistance out;
  out.t.reserve(records.size());
  out.distance.reserve(records.size());
  out.min_distance = std::numeric_limits<double>::infinity();
  for (const auto& r : records) {
    const double d = signed_distance(a, r.u1);
    if (d < out.min_distance) {
      out.min_distance = d;
      out.time_of_min = r.t;
    }
    if (!out.t.empty()) {
      const double t0 = out.t.back(), d0 = out.distance.back(), h = r.t - t0;
      if (d0 < 0 && d < 0)
        out.time_outside += h;
      else if (d0 < 0 || d < 0)
        out.time_outside += h * (d0 < 0 ? d0 / (d0 - d) : d / (d - d0));  // the part below 0
    }
    out.t.push_back(r.t);
    out.distance.push_back(d);
  }
  return out;
}

}  // namespace quadcert::analysis
