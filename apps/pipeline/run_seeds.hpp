#pragma once
// The seeds a run derives from its own: one per chart (the optimizer's) and one per connected
// component (the segmenter's), each depending only on the run's seed and the number, so results do
// not depend on the order in which threads pick the work up.

#include <cstdint>

namespace fa {

//! The seed of chart `chart` (SplitMix64's finalizer over the run's seed and the chart's number).
inline std::uint64_t chart_seed(std::uint64_t seed, std::uint64_t chart) {
  std::uint64_t z = seed + 0x9e3779b97f4a7c15ULL * (chart + 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

//! The segmenter's seed for component `component`: another stream than the charts' (the run's
//! seed with its bits flipped), so that component c and chart c draw unrelated numbers.
inline std::uint64_t component_seed(std::uint64_t seed, std::uint64_t component) {
  return chart_seed(~seed, component);
}

}  // namespace fa
