#pragma once
// Evenly spaced vertices by geodesic farthest-point sampling: each new sample is the vertex
// farthest (along the surface) from all samples taken so far.

#include <vector>

#include "core/geodesic_solver.hpp"

namespace fa {

struct FarthestPointSamples {
  std::vector<int> samples;         //!< in the order taken; samples[0] is the first vertex
  std::vector<double> distance;     //!< #V: distance to the nearest sample (kUnreachable off its component)
  std::vector<int> nearest_sample;  //!< #V: index into `samples` of the nearest one, -1 if unreachable
};

//! Up to `count` samples on the component of `first_vertex`, starting with it; fewer when the
//! component has fewer vertices. Ties go to the lowest vertex index, so the result is
//! deterministic. \throw ConfigError if count < 1; InputError if first_vertex is out of range or
//! isolated.
FarthestPointSamples farthest_point_samples(const GeodesicSolver& solver, int count, int first_vertex);

//! The sample vertices of farthest_point_samples.
std::vector<int> farthest_point_sampling(const GeodesicSolver& solver, int count, int first_vertex);

}  // namespace fa
