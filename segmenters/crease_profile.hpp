#pragma once
// Does a component look man-made (issue 21)? The paper's segmenter cuts protrusions of the average
// geodesic distance, which organic shapes have and CAD parts mostly do not: a plate, a bracket or a
// fan disk is made of planes, cylinders and cones meeting at sharp creases, and charts along those
// creases unfold with no stretch. Two figures tell the kinds apart without any unfolding, both
// independent of scale:
//  - the share of the area in faces that have a coplanar neighbour: a tessellated plane has them
//    everywhere, a cylinder or cone as quad strips too (each quad two coplanar triangles), a scan or
//    a sculpted surface seldom (the five paper models 4–11 %, other scans up to 50 %);
//  - the share of edges whose dihedral angle is sharp, which tells a CAD part from a smooth
//    surface of revolution or a planar-quad grid (a torus, a tunnel: all faces coplanar in pairs,
//    no crease).
// O(#F) time and memory.

#include <vector>

#include "core/mesh.hpp"
#include "core/topology.hpp"

namespace fa {

struct CreaseProfileOptions {
  //! Edges whose normals differ by more than this many degrees are sharp (default 40, the crease
  //! charts' `crease_degrees`).
  double crease_degrees = 40.0;
  //! Two faces across an edge are coplanar when their normals are within this many degrees
  //! (default 0.5).
  double flat_degrees = 0.5;
  //! A component looks man-made when at least this share of its area is in faces with a coplanar
  //! neighbour (default 0.6; the CAD parts of the shared set 0.81–1.0, the scans at most 0.5 but
  //! the beetle car body's 0.73) ...
  double min_flat_share = 0.6;
  //! ... and at least this share of its edges is sharp (default 0.01; the CAD parts 0.03–0.29, the
  //! beetle 0.004, a torus or a quad tunnel none).
  double min_sharp_share = 0.01;
};

struct CreaseProfile {
  double flat_share = 0.0;   //!< area of faces with a coplanar neighbour / area
  double sharp_share = 0.0;  //!< sharp inner edges / inner edges (edges of two faces of nonzero area)
  bool man_made = false;     //!< both shares at or above their thresholds
};

//! Per vertex of `mesh`, 2π minus the sum of its corner angles (the discrete Gaussian curvature
//! times its area); 0 at vertices on no face. Boundary vertices get the same sum, whose meaning is
//! a turning angle rather than a curvature: callers look at inner vertices.
std::vector<double> vertex_angle_defects(const Mesh& mesh);

//! Per vertex, whether it lies on a boundary edge of `topology`.
std::vector<char> boundary_vertices(const Topology& topology);

//! The figures of `component` (any mesh; `topology` is its build_topology). Zero-area faces count
//! for neither share.
CreaseProfile measure_crease_profile(const Mesh& component, const Topology& topology,
                                     const CreaseProfileOptions& options);

}  // namespace fa
