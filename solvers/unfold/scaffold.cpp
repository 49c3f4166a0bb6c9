#include "solvers/unfold/scaffold.hpp"

#include <deque>
#include <exception>

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include "core/errors.hpp"

namespace fa {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
struct VertexTag {
  int index = -1;  //!< into UnfoldingDomain::uv
};
struct FaceTag {
  int depth = -1;  //!< constraints crossed on the way from the unbounded face
};
using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<VertexTag, Kernel>;
using FaceBase =
    CGAL::Triangulation_face_base_with_info_2<FaceTag, Kernel, CGAL::Constrained_triangulation_face_base_2<Kernel>>;
using DataStructure = CGAL::Triangulation_data_structure_2<VertexBase, FaceBase>;
// Constraints may neither cross nor pass through a vertex: either would mean the chart overlaps.
using Triangulation =
    CGAL::Constrained_Delaunay_triangulation_2<Kernel, DataStructure, CGAL::No_constraint_intersection_tag>;

// Nesting depth of every face: flood fill without crossing constraints, one more at each.
void mark_depths(Triangulation& cdt) {
  std::deque<Triangulation::Face_handle> next_level = {cdt.infinite_face()};
  int depth = 0;
  while (!next_level.empty()) {
    std::deque<Triangulation::Face_handle> frontier;
    for (auto start : next_level) {
      if (start->info().depth >= 0) continue;
      std::deque<Triangulation::Face_handle> queue = {start};
      start->info().depth = depth;
      while (!queue.empty()) {
        auto face = queue.front();
        queue.pop_front();
        for (int i = 0; i < 3; ++i) {
          auto neighbour = face->neighbor(i);
          if (neighbour->info().depth >= 0) continue;
          if (cdt.is_constrained({face, i})) {
            frontier.push_back(neighbour);
          } else {
            neighbour->info().depth = depth;
            queue.push_back(neighbour);
          }
        }
      }
    }
    next_level = std::move(frontier);
    ++depth;
  }
}

}  // namespace

void place_virtual_square(UnfoldingDomain& domain) {
  Vec2 lo = Vec2::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  // The chart lies inside its outer boundary, so the constraint edges bound it.
  for (const auto& e : domain.constraint_edges)
    for (int v : e) {
      lo = lo.cwiseMin(domain.uv[v]);
      hi = hi.cwiseMax(domain.uv[v]);
    }
  const Vec2 centre = 0.5 * (lo + hi);
  const double half = domain.scaffold.square_margin * 0.5 * (hi - lo).maxCoeff();
  const int per_side = domain.num_square_vertices / 4;
  const Vec2 corners[4] = {centre + Vec2(-half, -half), centre + Vec2(half, -half), centre + Vec2(half, half),
                           centre + Vec2(-half, half)};
  for (int side = 0; side < 4; ++side)
    for (int k = 0; k < per_side; ++k) {
      const double s = static_cast<double>(k) / per_side;
      domain.uv[domain.num_chart_vertices + side * per_side + k] =
          (1.0 - s) * corners[side] + s * corners[(side + 1) % 4];
    }
}

std::vector<Face> triangulate_scaffold(const UnfoldingDomain& domain) {
  const std::string where = "chart '" + domain.chart_name + "': scaffold triangulation failed: ";
  Triangulation cdt;
  std::vector<Triangulation::Vertex_handle> handle(domain.uv.size());
  Triangulation::Vertex_handle last;
  // The points come in a spatially coherent order (the square, then the boundary loops edge by
  // edge), so the last one's face is a short walk from the next. Only a point strictly inside a
  // face is inserted from there: that face is the one any walk finds, so the triangulation is the
  // one the insertion without a hint builds, face by face in the same order. Any other point (on
  // an edge or a vertex, outside the hull) is inserted without a hint as before; CGAL's walk draws
  // from a generator seeded afresh per walk, so nothing else depends on the walks taken.
  auto insert_point = [&](const Kernel::Point_2& p) {
    if (last != Triangulation::Vertex_handle() && cdt.dimension() == 2) {
      Triangulation::Locate_type type;
      int index = 0;
      const Triangulation::Face_handle face = cdt.locate(p, type, index, last->face());
      if (type == Triangulation::FACE) return cdt.insert(p, type, face, index);
    }
    return cdt.insert(p);
  };
  auto insert = [&](int v) {
    if (handle[v] != Triangulation::Vertex_handle()) return;
    handle[v] = last = insert_point(Kernel::Point_2(domain.uv[v].x(), domain.uv[v].y()));
    if (handle[v]->info().index >= 0)
      throw SolverError(where + "vertices " + std::to_string(handle[v]->info().index) + " and " + std::to_string(v) +
                        " have the same UV");
    handle[v]->info().index = v;
  };
  try {
    for (int v = domain.num_chart_vertices; v < static_cast<int>(domain.uv.size()); ++v) insert(v);
    for (const auto& e : domain.constraint_edges) {
      insert(e[0]);
      insert(e[1]);
    }
    for (int v : domain.filler_only_vertices) insert(v);
    const int first_square = domain.num_chart_vertices;
    for (int k = 0; k < domain.num_square_vertices; ++k)
      cdt.insert_constraint(handle[first_square + k], handle[first_square + (k + 1) % domain.num_square_vertices]);
    for (const auto& e : domain.constraint_edges) cdt.insert_constraint(handle[e[0]], handle[e[1]]);
  } catch (const SolverError&) {
    throw;
  } catch (const std::exception& error) {
    throw SolverError(where + "the chart's boundary crosses itself (" + error.what() + ")");
  }
  mark_depths(cdt);
  std::vector<Face> faces;
  for (auto face = cdt.finite_faces_begin(); face != cdt.finite_faces_end(); ++face) {
    if (face->info().depth % 2 == 0) continue;  // outside the square, or inside the chart
    faces.push_back({face->vertex(0)->info().index, face->vertex(1)->info().index, face->vertex(2)->info().index});
  }
  return faces;
}

}  // namespace fa
