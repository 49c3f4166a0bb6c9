#pragma once
// The surface signal of the image-based quality measure (Zhang et al. 2005, §6.1): a continuous
// 3D checkerboard whose boxes are replaced by hats. Per axis, with t = (p - bbox_min) / L and
// L = (longest side of the bounding box) / 16,
//     hat(t) = 1 - |2 frac(t) - 1|        (0 at integers, 1 half way, piecewise linear)
// and the colour is (R, G, B) = (hat(t_x), hat(t_y), hat(t_z)), each channel in [0, 1]. The
// signal is continuous, its gradient is bounded by 2 / L in every direction, and its frequency
// is the same along each axis, so any loss of texture resolution shows up as colour error.

#include "core/mesh.hpp"

namespace fa {

//! 1 - |2 frac(t) - 1|: the hat of period 1, 0 at every integer and 1 at every half integer.
double checker_hat(double t);

class CheckerSignal {
 public:
  //! `periods` hats along the longest side of `box` (16 in the paper). A box of zero size gets
  //! period 1 so that the signal stays finite.
  explicit CheckerSignal(const BoundingBox& box, int periods = 16);
  //! The colour at a 3D point, each channel in [0, 1].
  Vec3 operator()(const Vec3& p) const;
  double period() const { return period_; }

 private:
  Vec3 origin_;
  double period_;
};

}  // namespace fa
