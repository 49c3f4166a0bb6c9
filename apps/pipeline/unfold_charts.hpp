#pragma once
// Unfolding a batch of charts on every thread of the current arena: each chart's start
// (Parameterizer::begin) first, largest first, then the rest of the costliest chart started.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "apps/pipeline/chart_budget.hpp"
#include "core/progress.hpp"
#include "solvers/unfold/parameterizer.hpp"

namespace fa {

//! Unfolds every request with `parameterizer`, a chart with chart_seed(seed, its number), named
//! "<path>: component C, chart N" in messages, and reports `stage` to `progress` by faces done
//! (with counts where the sink wants them). The results are in the requests' order and do not
//! depend on the number of threads. A chart's Error is recorded in its slot's `failure` for the
//! caller to decide about; CancelledError ends the batch.
std::vector<UnfoldedChart> unfold_charts(const std::vector<UnfoldRequest>& requests, const Parameterizer& parameterizer,
                                         const std::string& path, std::uint64_t seed, std::string_view stage,
                                         Progress& progress);

}  // namespace fa
