#include "analysis/radical_tessellation.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Regular_triangulation_2.h>
#include <CGAL/Regular_triangulation_face_base_2.h>
#include <CGAL/Regular_triangulation_vertex_base_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <cmath>
#include <utility>

namespace crater {
namespace {

// Exact predicates: the triangulation is the true one even for the co-circular centres of a
// square lattice; the power centres (constructions) are rounded, which only the edge lengths see.
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<
    std::uint32_t, Kernel, CGAL::Regular_triangulation_vertex_base_2<Kernel>>;
using FaceBase = CGAL::Regular_triangulation_face_base_2<Kernel>;
using Triangulation = CGAL::Regular_triangulation_2<
    Kernel, CGAL::Triangulation_data_structure_2<VertexBase, FaceBase>>;
using WeightedPoint = Triangulation::Weighted_point;

}  // namespace

RadicalTessellation radicalTessellation(const DiskSet& disks) {
  const std::size_t n = disks.size();
  RadicalTessellation out;
  out.neighbours.assign(n, {});
  out.bounded.assign(n, 0);
  std::vector<std::pair<WeightedPoint, std::uint32_t>> points;
  points.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    points.emplace_back(WeightedPoint(Kernel::Point_2(disks.x[k], disks.y[k]), disks.r[k] * disks.r[k]),
                        static_cast<std::uint32_t>(k));
  }
  Triangulation t;
  t.insert(points.begin(), points.end());
  if (t.dimension() < 2) return out;
  for (auto v = t.finite_vertices_begin(); v != t.finite_vertices_end(); ++v) out.bounded[v->info()] = 1;
  auto around_infinity = t.incident_vertices(t.infinite_vertex()), stop = around_infinity;
  do {
    out.bounded[around_infinity->info()] = 0;
  } while (++around_infinity != stop);
  // Each finite edge of the triangulation is dual to the cell edge joining the power
  // centres of its two faces; an edge with an infinite face is dual to a ray (hull).
  for (auto e = t.finite_edges_begin(); e != t.finite_edges_end(); ++e) {
    const auto face = e->first;
    const int i = e->second;
    const auto other = face->neighbor(i);
    if (t.is_infinite(face) || t.is_infinite(other)) continue;
    const auto a = t.dual(face), b = t.dual(other);
    const double length = std::hypot(a.x() - b.x(), a.y() - b.y());
    const std::uint32_t p = face->vertex(Triangulation::cw(i))->info();
    const std::uint32_t q = face->vertex(Triangulation::ccw(i))->info();
    out.neighbours[p].push_back({q, length});
    out.neighbours[q].push_back({p, length});
  }
  return out;
}

}  // namespace crater
