#include "metrics/checker_signal.hpp"

#include <cmath>

namespace fa {

double checker_hat(double t) {
  const double fraction = t - std::floor(t);
  return 1.0 - std::abs(2.0 * fraction - 1.0);
}

CheckerSignal::CheckerSignal(const BoundingBox& box, int periods)
    : origin_(box.min), period_(box.largest_side() / periods) {
  if (!(period_ > 0.0)) period_ = 1.0;
}

Vec3 CheckerSignal::operator()(const Vec3& p) const {
  const Vec3 t = (p - origin_) / period_;
  return Vec3(checker_hat(t.x()), checker_hat(t.y()), checker_hat(t.z()));
}

}  // namespace fa
