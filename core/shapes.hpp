#pragma once
// Procedural meshes with known geometry and topology, for tests, benchmarks and demos.
// Every shape is a consistently oriented manifold (normals point outward on closed shapes).

#include "core/mesh.hpp"

namespace fa::shapes {

//! Flat grid in the z = 0 plane over [0, width] x [0, height], nx by ny quads, each split in two.
//! An open disk.
Mesh grid(int nx, int ny, double width = 1.0, double height = 1.0);

//! Flat disk of the given radius in z = 0: `rings` concentric rings of `segments` vertices.
Mesh disk(int rings, int segments, double radius = 1.0);

//! Axis-aligned cube [-1,1]^3, each face an n by n grid. Genus 0.
Mesh cube(int n = 1);

//! Unit icosphere: an icosahedron subdivided `subdivisions` times (20 * 4^s faces). Genus 0.
Mesh icosphere(int subdivisions);

//! Ellipsoid with semi-axes a, b, c along x, y, z: the icosphere of `subdivisions` scaled. Genus 0.
Mesh ellipsoid(double a, double b, double c, int subdivisions);

//! Unit sphere by latitude/longitude: `stacks` bands, `slices` around, poles as single vertices.
Mesh uv_sphere(int stacks, int slices);

//! Torus around the z axis, tube centre radius R, tube radius r. Genus 1.
Mesh torus(double R, double r, int segments_around, int segments_tube);

//! Open cylinder around the z axis, z in [0, height]: two boundary loops.
Mesh open_cylinder(double radius, double height, int segments_around, int segments_height);

//! Open cone around the z axis: apex at (0,0,height), base circle of `radius` at z = 0 (one
//! boundary loop, the base).
Mesh open_cone(double radius, double height, int segments_around, int segments_height);

}  // namespace fa::shapes
