#pragma once
// Loop subdivision (Loop 1987) by OpenMesh's uniform subdivider: every level splits each triangle
// into four and smooths the vertices, so a mesh of F faces becomes one of 4^K·F faces with the same
// topology. The scale benchmark makes its large inputs this way from the shared meshes instead of
// committing files of millions of faces.

#include "core/mesh.hpp"

namespace fa {

//! `levels` rounds of Loop subdivision of an oriented manifold mesh without unreferenced vertices
//! (as validate_and_repair leaves it).
//! Boundaries are kept as boundaries (OpenMesh's boundary rule). Deterministic: the output's
//! vertices are the input's, in order, followed by one per edge of each level.
//! \throw InputError when the mesh is not manifold (a face OpenMesh cannot add).
Mesh loop_subdivide(const Mesh& mesh, int levels);

}  // namespace fa
