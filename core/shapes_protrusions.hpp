#pragma once
// Shapes with protrusions of known position, for tests of AGD maxima and feature detection.

#include <vector>

#include "core/mesh.hpp"

namespace fa::shapes {

struct SphereWithArmsOptions {
  double radius = 1.0;             //!< of the central sphere
  double arm_length = 3.0;         //!< from the sphere surface to the start of the tip cap
  int face_subdivisions = 16;      //!< cube-sphere grid per cube face (even)
  int arm_width = 4;               //!< arm cross-section in grid cells (even, < face_subdivisions)
};

struct ProtrusionShape {
  Mesh mesh;
  std::vector<int> tips;  //!< the vertex at the end of each protrusion
};

//! A sphere (cube-sphere grid) with four round arms along +x, -x, +y, -y: each arm starts from a
//! square hole of arm_width x arm_width cells in a cube face, continues as a cylinder of the hole's
//! mean radius (about radius * sin(atan(arm_width / face_subdivisions))) and ends in a hemisphere
//! whose pole is the tip vertex. Closed, genus 0, outward oriented; symmetric under rotations by
//! 90 degrees about z up to the triangulation's diagonals. \throw ConfigError on bad options.
ProtrusionShape sphere_with_four_arms(const SphereWithArmsOptions& options = {});

}  // namespace fa::shapes
