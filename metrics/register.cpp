#include "metrics/register.hpp"

#include <mutex>

#include "metrics/arap_distortion.hpp"
#include "metrics/area_distortion.hpp"
#include "metrics/conformal_mips.hpp"
#include "metrics/exponential_symmetric_dirichlet.hpp"
#include "metrics/green_lagrange.hpp"
#include "metrics/sander_l2.hpp"
#include "metrics/sander_linf.hpp"
#include "metrics/sorkine_stretch.hpp"
#include "metrics/stretch_metric.hpp"
#include "metrics/symmetric_dirichlet.hpp"

namespace fa {

void register_metrics() {
  static std::once_flag once;
  std::call_once(once, [] {
    // Each stretch metric adds itself here.
    auto& metrics = StretchMetricRegistry::instance();
    metrics.add("green-lagrange", "Green-Lagrange E_t (paper eq. 19), 0 for an isometry",
                [](OptionReader&) { return std::make_unique<GreenLagrangeMetric>(); });
    metrics.add("sander-l2", "Sander 2001 L2 stretch sqrt((a+c)/2) (eq. 15), needs the global scale rho",
                [](OptionReader&) { return std::make_unique<SanderL2Metric>(); });
    metrics.add("sander-linf", "Sander 2001 Linf stretch gamma_max (eq. 14), needs the global scale rho",
                [](OptionReader&) { return std::make_unique<SanderLinfMetric>(); });
    metrics.add("sorkine", "Sorkine 2002 stretch max(gamma_max, 1/gamma_min)",
                [](OptionReader&) { return std::make_unique<SorkineStretchMetric>(); });
    metrics.add("symmetric-dirichlet", "symmetric Dirichlet |J|^2 + |J^-1|^2 (4 for an isometry)",
                [](OptionReader&) { return std::make_unique<SymmetricDirichletMetric>(); });
    metrics.add("conformal-mips", "Hormann & Greiner 2000 conformal MIPS |J|^2 / det J (2 for a similarity)",
                [](OptionReader&) { return std::make_unique<ConformalMipsMetric>(); });
    metrics.add("exp-symmetric-dirichlet",
                "Rabinovich 2017 exponential symmetric Dirichlet exp(s (|J|^2 + |J^-1|^2 - 4)), option s (0.1); "
                "scale: absolute",
                [](OptionReader& options) {
                  double s = 0.1;
                  options.read("s", s);
                  return std::make_unique<ExponentialSymmetricDirichletMetric>(s);
                });
    metrics.add("arap", "Liu 2008 as-rigid-as-possible |J - R|^2 (0 for an isometry); scale: absolute",
                [](OptionReader&) { return std::make_unique<ArapDistortionMetric>(); });
    metrics.add("area-distortion", "area distortion det J + 1 / det J (2 for an area-preserving map)",
                [](OptionReader&) { return std::make_unique<AreaDistortionMetric>(); });
  });
}

}  // namespace fa
