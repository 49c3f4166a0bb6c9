#pragma once
// The paper's optimizer, after Sander et al. 2001: one vertex at a time, along a random line
// through it, the position inside its kernel (where no triangle around it flips) that minimizes
// the energy of its triangles, found by golden-section search; sweep after sweep over all
// movable vertices (boundary ones too, with the scaffold) until the energy stops falling.

#include "solvers/optimize/optimizer.hpp"

namespace fa {

struct RandomLineSearchOptions {
  SweepOptions sweeps;
  int line_iterations = 20;  //!< golden-section steps per vertex (default 20)
  //! The search stays within this fraction of the kernel along the line (default 0.9), so that a
  //! move never creates a near-degenerate triangle.
  double kernel_fraction = 0.9;
  void read(OptionReader& options);
};

class RandomLineSearchOptimizer : public Optimizer {
 public:
  explicit RandomLineSearchOptimizer(RandomLineSearchOptions options) : options_(options) {}
  std::string name() const override { return "random-line-search"; }
  std::vector<std::string> seeded_choices() const override { return {"random line search directions"}; }
  OptimizationReport optimize(UnfoldingDomain& domain, const StretchMetric& metric, std::uint64_t seed,
                              Progress& progress) const override;

 private:
  RandomLineSearchOptions options_;
};

}  // namespace fa
