#pragma once
// Closed surfaces of revolution around the z axis: capsules and other profiles with known
// geometry, for tests of the feature segmenter (a capsule is the simplest linear shape).

#include <vector>

#include "core/mesh.hpp"

namespace fa::shapes {

//! A closed surface of revolution: ring i at height z[i] with radius r[i] (slices vertices), for
//! the interior entries; the first and last entries are the two poles (single vertices at
//! (0, 0, z.front()) and (0, 0, z.back())). Outward oriented when z increases.
//! \pre z.size() == r.size() >= 3, z increasing, r[i] > 0 inside, slices >= 3.
Mesh surface_of_revolution(const std::vector<double>& z, const std::vector<double>& r, int slices);

//! A cylinder of `radius` and `length` along z (centred at the origin) closed by two hemispherical
//! caps; `rings` rings along the cylinder, `cap_rings` per cap.
Mesh capsule(double radius, double length, int slices, int rings, int cap_rings);

}  // namespace fa::shapes
