#pragma once
// The Packer plug-in interface: places unfolded charts without overlap in the unit square.
// Implementations register under a name in Registry<Packer>.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/chart.hpp"
#include "core/progress.hpp"
#include "core/registry.hpp"

namespace fa {

class Packer {
 public:
  virtual ~Packer() = default;
  virtual std::string name() const = 0;
  //! Moves, scales (one factor for all charts unless an option says otherwise) and possibly
  //! rotates or mirrors each chart's uv so that all lie in [0,1]^2 without overlap. Returns
  //! figures for the report (packing efficiency, ...). \throw InputError when `charts` is empty.
  virtual nlohmann::json pack(std::vector<ChartUV>& charts, Progress& progress) const = 0;
};

using PackerRegistry = Registry<Packer>;

//! Registers the parameterizers, optimizers and packers of this folder (idempotent).
void register_solvers();

}  // namespace fa
