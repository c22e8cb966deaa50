// The Python module `hominglab`: the core's datasets, matching, homing vectors and vector
// fields for analysis scripts. README "Python" shows it in use; tests/python/ tests it.
#include "bindings.h"
#include "hominglab/version.h"
#include "util/errors.h"

PYBIND11_MODULE(hominglab, m) {
  m.doc() = "HomingLab: visual homing datasets, correspondences, homing vectors and vector fields";
  m.attr("__version__") = hl::kVersion;
  // Bad input in a file (the message names file, line and field) is a ValueError, as a bad
  // argument is; hominglab.DatasetError lets a script tell the two apart.
  pybind11::register_exception<hl::DatasetError>(m, "DatasetError", PyExc_ValueError);
  hl::py::bindDataset(m);
  hl::py::bindHoming(m);
  hl::py::bindPlayback(m);
}
