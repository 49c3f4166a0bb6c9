#pragma once
// Patch creation (paper §3.5): every feature region, a closed genus-0 surface without large
// protrusions, becomes one or two topological disks according to its profile — a linear
// ellipsoid is cut open along its longest shortest path, a flat ellipsoid split into the geodesic
// Voronoi regions of its two extreme points along the smallest principal axis, and a sphere into
// the two halves of a baseball. Curved cylinders (the centre outside the shape, so the antipodal
// points along the axes cannot all be found) are treated as linear ellipsoids.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/chart.hpp"
#include "core/geodesic_solver.hpp"
#include "core/topology.hpp"  // is_topological_disk, what every chart is
#include "segmenters/feature_identification.hpp"
#include "segmenters/shape_profile.hpp"

namespace fa {

struct PatchCreationOptions {
  //! Spheres get the baseball decomposition; false treats them as flat ellipsoids (two
  //! hemispheres), the alternative the paper rejects for its stretch.
  bool baseball = true;
  //! A flat region with a side that is mostly filler (an open dome or dish, closed over its rim)
  //! becomes one chart of its input faces, when they are a disk, instead of a half and a ring
  //! around the filler (option `join_filled_sides`; not in the paper).
  bool join_filled_sides = true;
  GeodesicBackend backend = GeodesicBackend::FastMarching;  //!< for q and the Voronoi regions
};

struct PatchCreationReport {
  int linear = 0;            //!< regions cut as linear ellipsoids (curved cylinders included)
  int flat = 0;              //!< regions split as flat ellipsoids
  int sphere = 0;            //!< regions split as baseballs
  int curved_cylinders = 0;  //!< flat or sphere profiles treated as linear (centre outside, or an
                             //!< antipodal point missing)
  int repairs = 0;           //!< constructions that did not give the expected disks and were split
  int extra_charts = 0;      //!< charts added by those repairs
  //! flat regions whose filled side (more filler than input area: an open dome or dish closed
  //! over its rim) became one chart of their input faces instead of two halves
  int filled_sides_joined = 0;
  nlohmann::json to_json() const;
};

//! The point where the ray from `origin` along `direction` leaves the surface for the last time,
//! as the vertex of the hit face nearest to it; -1 when the ray misses the surface.
int farthest_ray_exit(const Mesh& mesh, const Vec3& origin, const Vec3& direction);

//! Generalized winding number of a closed, outward-oriented surface around `point` (sum of the
//! signed solid angles of its triangles over 4 pi): about 1 inside, 0 outside.
double winding_number(const Mesh& mesh, const Vec3& point);

//! Splits a surface into topological disks by disk-preserving region growing from its first
//! face (ordered by distance from it); each leftover part becomes a disk of its own.
std::vector<TrackedMesh> split_into_disks(const TrackedMesh& surface);

//! The charts of one feature region (see the file comment). Every chart is a topological disk;
//! chart.region = region_id and chart.profile the construction used ("linear", "flat",
//! "sphere"). \throw TopologyError when the region is not a closed connected surface.
std::vector<Chart> create_patches(const FeatureRegion& region, int region_id, const PatchCreationOptions& options,
                                  PatchCreationReport& report);

}  // namespace fa
