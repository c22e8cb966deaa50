// hominglab.match, home_vector, method_names and field: the CLI's match, home and field.
#include <pybind11/stl.h>

#include <cmath>

#include "arrays.h"
#include "bindings.h"
#include "cancellable.h"
#include "eval/grid_field.h"
#include "homing/registry.h"
#include "options.h"
#include "pipeline/compare_pair.h"

namespace hl::py {

namespace {

namespace pyb = pybind11;

pyb::object optionalDeg(const std::optional<double>& v) {
  return v ? pyb::object(pyb::float_(deg(*v))) : pyb::object(pyb::none());
}
pyb::object optional(const std::optional<double>& v) {
  return v ? pyb::object(pyb::float_(*v)) : pyb::object(pyb::none());
}

const Snapshot& snapshotOf(const Dataset& ds, const std::string& id) {
  const Snapshot* s = ds.find(id);
  if (!s) throw pyb::key_error("no snapshot '" + id + "' in " + ds.name);
  return *s;
}

// Every candidate of the pair: status, pixels, bearings and 3D points (NaN where a view has
// no depth), one row per match in home-feature order.
pyb::dict matchDict(const PairMatches& p) {
  const double nan = std::nan("");
  std::vector<std::string> status;
  std::vector<double> home_px, current_px, bearings, home_xyz, current_xyz;
  for (const Match& m : p.result.matches) {
    status.push_back(toString(m.status));
    const cv::Point2d h = p.home.keypoints[static_cast<size_t>(m.home)].pt;
    const cv::Point2d c = p.current.keypoints[static_cast<size_t>(m.current)].pt;
    home_px.insert(home_px.end(), {h.x, h.y});
    current_px.insert(current_px.end(), {c.x, c.y});
    const auto hb = p.home_view.bearing(h), cb = p.current_view.bearing(c);
    bearings.insert(bearings.end(), {hb ? deg(*hb) : nan, cb ? deg(*cb) : nan});
    for (auto [view, px, out] :
         {std::tuple{&p.home_view, h, &home_xyz}, std::tuple{&p.current_view, c, &current_xyz}}) {
      const auto q = view->point(px);
      out->insert(out->end(), {q ? q->x() : nan, q ? q->y() : nan, q ? q->z() : nan});
    }
  }
  pyb::dict d;
  d["status"] = status;
  d["home_px"] = table(home_px, 2);
  d["current_px"] = table(current_px, 2);
  d["bearings_deg"] = table(bearings, 2);  // columns: home, current (robot frame, CCW)
  d["home_xyz_m"] = table(home_xyz, 3);
  d["current_xyz_m"] = table(current_xyz, 3);
  d["home_features"] = p.home.size();
  d["current_features"] = p.current.size();
  d["kept"] = p.result.kept();
  return d;
}

struct PyVector {
  std::string method, status, reason;
  double direction_deg = 0;
  pyb::object distance_m, heading_change_deg, relative_distance, errors;
  int used = 0;
  double seconds = 0;
};

PyVector vectorOf(const MethodResult& r) {
  PyVector v;
  v.method = r.method;
  v.status = toString(r.vector.status);
  v.reason = r.vector.reason;
  v.direction_deg = r.vector.has_direction ? deg(r.vector.direction) : std::nan("");  // ridf: NaN
  v.distance_m = optional(r.vector.distance);
  v.heading_change_deg = optionalDeg(r.vector.heading_change);
  v.relative_distance = optional(r.vector.relative_distance);
  v.used = r.vector.used;
  v.seconds = r.vector.seconds;
  v.errors = pyb::none();
  if (r.errors) {
    pyb::dict e;
    e["direction_deg"] = optionalDeg(r.errors->direction);
    e["heading_change_deg"] = optionalDeg(r.errors->heading_change);
    e["distance_m"] = optional(r.errors->distance);
    v.errors = e;
  }
  return v;
}

pyb::dict rowDict(const FieldRow& r) {
  pyb::dict d;
  d["pair"] = r.pair;
  d["home"] = r.home;
  d["current"] = r.current;
  d["i"] = r.cell.i;
  d["j"] = r.cell.j;
  d["x_m"] = r.position.x();
  d["y_m"] = r.position.y();
  d["method"] = r.method;
  d["status"] = toString(r.status);
  d["kept"] = r.kept;
  d["used"] = r.used;
  d["direction_deg"] = optionalDeg(r.direction);
  d["truth_deg"] = deg(r.truth);
  d["error_deg"] = optionalDeg(r.error);
  return d;
}

}  // namespace

void bindHoming(pyb::module_& m) {
  m.def("method_names", &methodNames, "every registered homing method, in the method table's order");

  m.def(
      "match",
      [](const Dataset& ds, const std::string& home, const std::string& current, const pyb::object& options,
         const pyb::kwargs& kwargs) {
        const PyOptions o = readOptions(options, kwargs);
        const PairMatches p = cancellable([&](const JobContext&) {
          return matchSnapshots(ds, snapshotOf(ds, home), snapshotOf(ds, current), o.features, nullptr);
        });
        return matchDict(p);
      },
      pyb::arg("dataset"), pyb::arg("home"), pyb::arg("current"), pyb::arg("options") = pyb::none(),
      "Match two snapshots: dict of status (list), home_px and current_px (n x 2), bearings_deg (n x 2), "
      "home_xyz_m and current_xyz_m (n x 3, NaN without depth). Feature options as in home_vector.");

  pyb::class_<PyVector>(m, "HomeVector", "A method's homing vector for a pair, with its errors against truth.")
      .def_readonly("method", &PyVector::method)
      .def_readonly("status", &PyVector::status, "ok, too-few-matches or degenerate")
      .def_readonly("reason", &PyVector::reason)
      .def_readonly("direction_deg", &PyVector::direction_deg, "towards home, robot frame, CCW from forward")
      .def_readonly("distance_m", &PyVector::distance_m, "None when the method has no scale")
      .def_readonly("relative_distance", &PyVector::relative_distance)
      .def_readonly("heading_change_deg", &PyVector::heading_change_deg)
      .def_readonly("used", &PyVector::used, "correspondences the method used")
      .def_readonly("seconds", &PyVector::seconds)
      .def_readonly("errors", &PyVector::errors, "dict direction_deg, heading_change_deg, distance_m against truth")
      .def("__repr__", [](const PyVector& v) {
        return "<hominglab.HomeVector " + v.method + " " + v.status + " " + std::to_string(v.direction_deg) + " deg>";
      });

  m.def(
      "home_vector",
      [](const Dataset& ds, const std::string& home, const std::string& current, const std::string& method,
         const std::string& preset, const pyb::object& options, const pyb::kwargs& kwargs) {
        const PyOptions o = readOptions(options, kwargs, preset);
        const PairComparison c = cancellable([&](const JobContext&) {
          return comparePair(ds, snapshotOf(ds, home), snapshotOf(ds, current), o.features, nullptr, {method},
                             o.homing);
        });
        return vectorOf(c.results.at(0));
      },
      pyb::arg("dataset"), pyb::arg("home"), pyb::arg("current"), pyb::arg("method") = "rigid", pyb::arg("preset") = "",
      pyb::arg("options") = pyb::none(),
      "One method's homing vector from `current` to `home`. Options by name, as a dict "
      "(options={'match.ratio': 0.8}) or keywords (match__ratio=0.8); preset: a built-in name or a file.");

  m.def(
      "field",
      [](const Dataset& ds, const std::string& home, const std::vector<std::string>& methods, const std::string& preset,
         int threads, const pyb::object& options, const pyb::kwargs& kwargs) {
        const PyOptions po = readOptions(options, kwargs, preset);
        GridFieldOptions o;
        o.methods = methods.empty() ? drivableMethodNames() : methods;  // every method with a direction
        o.homing = po.homing;
        o.features = po.features;
        o.threads = threads;
        if (const std::string e = o.check(); !e.empty()) throw std::invalid_argument(e);
        const auto rows =
            cancellable([&](const JobContext& ctx) { return computeGridField(ds, {home}, o, nullptr, nullptr, ctx); });
        pyb::list out;
        for (const FieldRow& r : rows) out.append(rowDict(r));
        return out;
      },
      pyb::arg("dataset"), pyb::arg("home"), pyb::arg("methods") = std::vector<std::string>{}, pyb::arg("preset") = "",
      pyb::arg("threads") = 0, pyb::arg("options") = pyb::none(),
      "The CLI's field rows for one home (list of dict, world-frame degrees): every method (default all) at every "
      "other grid cell, with its error against the true direction.");
}

}  // namespace hl::py
