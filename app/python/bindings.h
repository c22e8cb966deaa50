#pragma once
// The parts of the hominglab module, each adding its functions and classes (module.cpp).
#include <pybind11/pybind11.h>

namespace hl::py {

void bindDataset(pybind11::module_& m);   // load_dataset, Dataset, Snapshot
void bindHoming(pybind11::module_& m);    // method_names, match, home_vector, field
void bindPlayback(pybind11::module_& m);  // playback

}  // namespace hl::py
