#pragma once
// The stages one by one in Python (include/featureatlas/stages.hpp): fa.agd, fa.segment,
// fa.image_error and fa.run_experiment, with the GIL released while they work.

#include <pybind11/pybind11.h>

namespace fa::python {

//! Adds the functions and the Segmentation class to the module.
void define_stages(pybind11::module_& m);

}  // namespace fa::python
