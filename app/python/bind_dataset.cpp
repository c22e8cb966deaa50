// hominglab.load_dataset, Dataset and Snapshot: what a dataset holds, with its views as numpy.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cmath>

#include "arrays.h"
#include "bindings.h"
#include "cancellable.h"
#include "dataset/load.h"
#include "options.h"

namespace hl::py {

namespace {

namespace pyb = pybind11;

pyb::object groundTruth(const Snapshot& s) {
  if (!s.ground_truth) return pyb::none();
  const Pose& p = *s.ground_truth;
  pyb::dict d;
  d["x_m"] = p.x;
  d["y_m"] = p.y;
  d["heading_deg"] = deg(p.heading);
  d["roll_deg"] = deg(p.tilt.roll);
  d["pitch_deg"] = deg(p.tilt.pitch);
  return d;
}

pyb::list views(const Dataset& ds, const Snapshot& s) {
  const std::vector<View> loaded = cancellable([&](const JobContext&) { return loadViews(ds, s); });
  pyb::list out;
  for (const View& v : loaded) {
    pyb::dict d;
    d["name"] = v.spec.name;
    d["kind"] = toString(v.spec.kind);
    d["image"] = imageArray(v.image);
    d["depth"] = v.depth.empty() ? pyb::object(pyb::none()) : pyb::object(imageArray(v.depth));
    out.append(d);
  }
  return out;
}

}  // namespace

void bindDataset(pyb::module_& m) {
  pyb::class_<Snapshot>(m, "Snapshot", "One snapshot: its id, set, ground truth and sensor readings.")
      .def_readonly("id", &Snapshot::id)
      .def_readonly("set", &Snapshot::set)
      .def_property_readonly("ground_truth", &groundTruth, "dict x_m, y_m, heading_deg, roll_deg, pitch_deg, or None")
      .def_property_readonly(
          "imu",
          [](const Snapshot& s) -> pyb::object {
            if (!s.imu) return pyb::none();
            pyb::dict d;
            d["roll_deg"] = deg(s.imu->roll);
            d["pitch_deg"] = deg(s.imu->pitch);
            return d;
          },
          "measured roll and pitch (dict, degrees), or None")
      .def_property_readonly(
          "compass_deg",
          [](const Snapshot& s) -> pyb::object {
            return s.compass ? pyb::object(pyb::float_(deg(*s.compass))) : pyb::object(pyb::none());
          },
          "measured heading, degrees CCW from world X, or None")
      .def_property_readonly(
          "sonar_m",
          [](const Snapshot& s) -> pyb::object {
            if (!s.sonar) return pyb::none();
            return pyb::object(table(std::vector<double>(s.sonar->begin(), s.sonar->end()), 1).attr("ravel")());
          },
          "sonar ranges in the dataset's sonar order (numpy, m), or None")
      .def_property_readonly(
          "cell",
          [](const Snapshot& s) -> pyb::object {
            if (!s.cell) return pyb::none();
            return pyb::make_tuple(s.cell->i, s.cell->j);
          },
          "grid cell (i, j) of a grid database, or None")
      .def("__repr__", [](const Snapshot& s) { return "<hominglab.Snapshot " + s.id + ">"; });

  pyb::class_<Dataset>(m, "Dataset", "A loaded dataset: its views' specs, snapshots and layout.")
      .def_readonly("name", &Dataset::name)
      .def_property_readonly("root", [](const Dataset& d) { return d.root.string(); })
      .def_readonly("format", &Dataset::format)
      .def_readonly("snapshots", &Dataset::snapshots, "every snapshot, in the dataset's order")
      .def_readonly("warnings", &Dataset::warnings)
      .def_property_readonly("view_names",
                             [](const Dataset& d) {
                               std::vector<std::string> n;
                               for (const auto& v : d.views) n.push_back(v.name);
                               return n;
                             })
      .def_property_readonly(
          "grid",
          [](const Dataset& d) -> pyb::object {
            if (!d.grid) return pyb::none();
            pyb::dict g;
            g["nx"] = d.grid->nx;
            g["ny"] = d.grid->ny;
            g["spacing_m"] = pyb::make_tuple(d.grid->spacing.x(), d.grid->spacing.y());
            g["origin_m"] = pyb::make_tuple(d.grid->origin.x(), d.grid->origin.y());
            return g;
          },
          "dict nx, ny, spacing_m, origin_m of a grid database, or None")
      .def(
          "snapshot",
          [](const Dataset& d, const std::string& id) -> const Snapshot& {
            const Snapshot* s = d.find(id);
            if (!s) throw pyb::key_error("no snapshot '" + id + "' in " + d.name);
            return *s;
          },
          pyb::return_value_policy::reference_internal, pyb::arg("id"))
      .def(
          "views",
          [](const Dataset& d, const std::string& id) {
            const Snapshot* s = d.find(id);
            if (!s) throw pyb::key_error("no snapshot '" + id + "' in " + d.name);
            return views(d, *s);
          },
          pyb::arg("id"),
          "the snapshot's views: list of dict name, kind, image (numpy uint8, RGB), depth (float32 m, 0 = none, or "
          "None)")
      .def("__len__", [](const Dataset& d) { return d.snapshots.size(); })
      .def("__repr__", [](const Dataset& d) {
        return "<hominglab.Dataset " + d.name + ": " + std::to_string(d.snapshots.size()) + " snapshots>";
      });

  m.def(
      "load_dataset",
      [](const std::string& path, const std::string& format, const pyb::kwargs& kwargs) {
        const LoadOptions o = readLoadOptions(format, kwargs);
        return cancellable([&](const JobContext& ctx) { return loadDataset(path, o, ctx); });
      },
      pyb::arg("path"), pyb::arg("format") = "auto",
      "Load a dataset of any supported format; load options as keywords (spacing_m=, intrinsics=, depth_scale_m=, "
      "baseline_m=, max_time_gap_s=, imu_axes=).");
}

}  // namespace hl::py
