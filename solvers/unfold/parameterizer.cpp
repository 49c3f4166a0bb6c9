#include "solvers/unfold/parameterizer.hpp"

namespace fa {

namespace {

// Parameterizer::begin's default: the whole parameterization in finish().
class DeferredChart : public PendingChart {
 public:
  DeferredChart(const Parameterizer& parameterizer, const Chart& chart, std::string chart_name, std::uint64_t seed)
      : parameterizer_(parameterizer), chart_(chart), chart_name_(std::move(chart_name)), seed_(seed) {}
  double expected_cost() const override { return chart_.mesh.num_faces(); }
  ChartUV finish(Progress& progress) override { return parameterizer_.parameterize(chart_, chart_name_, seed_, progress); }

 private:
  const Parameterizer& parameterizer_;
  const Chart& chart_;
  std::string chart_name_;
  std::uint64_t seed_;
};

}  // namespace

std::unique_ptr<PendingChart> Parameterizer::begin(const Chart& chart, const std::string& chart_name,
                                                   std::uint64_t seed, Progress&) const {
  return std::make_unique<DeferredChart>(*this, chart, chart_name, seed);
}

}  // namespace fa
