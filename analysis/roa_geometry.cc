#include "analysis/roa_geometry.h"

#include <CGAL/Alpha_shape_2.h>
#include <CGAL/Alpha_shape_3.h>
#include <CGAL/Alpha_shape_cell_base_3.h>
#include <CGAL/Alpha_shape_face_base_2.h>
#include <CGAL/Alpha_shape_vertex_base_2.h>
#include <CGAL/Alpha_shape_vertex_base_3.h>
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/convex_hull_2.h>

#include <cmath>
#include <iterator>

namespace quadcert::analysis::roa {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;

using Vb2 = CGAL::Alpha_shape_vertex_base_2<K>;
using Fb2 = CGAL::Alpha_shape_face_base_2<K>;
using Tds2 = CGAL::Triangulation_data_structure_2<Vb2, Fb2>;
using Dt2 = CGAL::Delaunay_triangulation_2<K, Tds2>;
using Alpha2 = CGAL::Alpha_shape_2<Dt2>;

using Vb3 = CGAL::Alpha_shape_vertex_base_3<K>;
using Cb3 = CGAL::Alpha_shape_cell_base_3<K>;
using Tds3 = CGAL::Triangulation_data_structure_3<Vb3, Cb3>;
using Dt3 = CGAL::Delaunay_triangulation_3<K, Tds3, CGAL::Fast_location>;
using Alpha3 = CGAL::Alpha_shape_3<Dt3>;

}  // namespace

Hull2 hulls_2d(const std::vector<double>& inside, const std::vector<double>& outside, double alpha,
               double optimal_factor) {
  Hull2 h;
  std::vector<K::Point_2> pts;
  pts.reserve(inside.size() / 2);
  for (std::size_t i = 0; i + 1 < inside.size(); i += 2) pts.emplace_back(inside[i], inside[i + 1]);
  h.points = static_cast<int>(pts.size());
  Alpha2 as(pts.begin(), pts.end(), K::FT(0), Alpha2::REGULARIZED);
  if (as.dimension() < 2) {
    h.message = "fewer than 3 affinely independent converged points: no area";
    return h;
  }
  {
    const auto opt = as.find_optimal_alpha(1);
    h.alpha_opt = opt == as.alpha_end() ? 0.0 : CGAL::to_double(*opt);
  }
  if (alpha > 0) {
    h.alpha = alpha;
  } else {
    h.alpha = optimal_factor * h.alpha_opt;
    h.alpha_optimal = true;
  }
  as.set_alpha(K::FT(h.alpha));
  h.alpha_components = static_cast<int>(as.number_solid_components());
  for (auto f = as.finite_faces_begin(); f != as.finite_faces_end(); ++f) {
    const double a = CGAL::to_double(K::Triangle_2(f->vertex(0)->point(), f->vertex(1)->point(),
                                                   f->vertex(2)->point()).area());
    h.convex_area += std::fabs(a);
    if (as.classify(f) == Alpha2::INTERIOR) h.alpha_area += std::fabs(a);
  }
  {  // hull vertices = the neighbours of the infinite vertex
    auto v = as.incident_vertices(as.infinite_vertex());
    const auto first = v;
    do ++h.convex_vertices;
    while (++v != first);
  }
  {
    std::vector<K::Point_2> ch;
    CGAL::convex_hull_2(pts.begin(), pts.end(), std::back_inserter(ch));  // CCW, no collinear points
    for (const auto& q : ch) h.convex_hull.push_back({CGAL::to_double(q.x()), CGAL::to_double(q.y())});
  }
  for (auto e = as.alpha_shape_edges_begin(); e != as.alpha_shape_edges_end(); ++e) {
    const auto s = as.segment(*e);
    h.alpha_boundary.push_back({CGAL::to_double(s.source().x()), CGAL::to_double(s.source().y()),
                                CGAL::to_double(s.target().x()), CGAL::to_double(s.target().y())});
  }
  Dt2::Face_handle hint;
  for (std::size_t i = 0; i + 1 < outside.size(); i += 2) {
    const K::Point_2 q(outside[i], outside[i + 1]);
    Dt2::Locate_type lt;
    int li;
    const auto f = as.locate(q, lt, li, hint);
    hint = f;
    if (lt == Dt2::OUTSIDE_CONVEX_HULL || lt == Dt2::OUTSIDE_AFFINE_HULL || as.is_infinite(f)) continue;
    ++h.outside_in_convex;
    if (as.classify(f) == Alpha2::INTERIOR) ++h.outside_in_alpha;
  }
  return h;
}

Hull3 hulls_3d(const std::vector<double>& inside, const std::vector<double>& outside, double alpha,
               double optimal_factor) {
  Hull3 h;
  std::vector<K::Point_3> pts;
  pts.reserve(inside.size() / 3);
  for (std::size_t i = 0; i + 2 < inside.size(); i += 3) pts.emplace_back(inside[i], inside[i + 1], inside[i + 2]);
  h.points = static_cast<int>(pts.size());
  Alpha3 as(pts.begin(), pts.end(), K::FT(0), Alpha3::REGULARIZED);
  if (as.dimension() < 3) {
    h.message = "fewer than 4 affinely independent converged points: no volume";
    return h;
  }
  {
    const auto opt = as.find_optimal_alpha(1);
    h.alpha_opt = opt == as.alpha_end() ? 0.0 : CGAL::to_double(*opt);
  }
  if (alpha > 0) {
    h.alpha = alpha;
  } else {
    h.alpha = optimal_factor * h.alpha_opt;
    h.alpha_optimal = true;
  }
  as.set_alpha(K::FT(h.alpha));
  h.alpha_components = static_cast<int>(as.number_of_solid_components());
  for (auto c = as.finite_cells_begin(); c != as.finite_cells_end(); ++c) {
    const double v = std::fabs(CGAL::to_double(
        CGAL::volume(c->vertex(0)->point(), c->vertex(1)->point(), c->vertex(2)->point(), c->vertex(3)->point())));
    h.convex_volume += v;
    if (as.classify(c) == Alpha3::INTERIOR) h.alpha_volume += v;
  }
  Dt3::Cell_handle hint;
  for (std::size_t i = 0; i + 2 < outside.size(); i += 3) {
    const K::Point_3 q(outside[i], outside[i + 1], outside[i + 2]);
    Dt3::Locate_type lt;
    int li, lj;
    const auto c = as.locate(q, lt, li, lj, hint);
    hint = c;
    if (lt == Dt3::OUTSIDE_CONVEX_HULL || lt == Dt3::OUTSIDE_AFFINE_HULL || as.is_infinite(c)) continue;
    ++h.outside_in_convex;
    if (as.classify(c) == Alpha3::INTERIOR) ++h.outside_in_alpha;
  }
  return h;
}

}  // namespace quadcert::analysis::roa
