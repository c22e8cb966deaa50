#include "experiments/bearing_only/bearing_only_fields_experiment.h"

#include <limits>

#include "experiments/bearing_only/bearing_only_fields_report.h"
#include "experiments/bearing_only/bearing_only_fields_units.h"
#include "util/number_format.h"

namespace hl {

namespace {

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ",") + x;
  return s;
}

}  // namespace

BearingOnlyFieldsOptions bearingOnlyFieldsOptions(const ExperimentArgs& a) {
  BearingOnlyFieldsOptions o;
  o.trials = static_cast<int>(a.integer("trials", 1, 1000000));
  o.predsearch_trials = static_cast<int>(a.integer("predsearch-trials", 0, 1000000));
  o.seed = static_cast<std::uint64_t>(a.integer("seed", 0, std::numeric_limits<long long>::max()));
  o.threads = a.threads;
  o.methods = a.list("methods");
  o.sweeps = a.list("sweeps");
  const auto reading = compassReadingFromString(a.text("compass-reading"));
  if (!reading) throw std::invalid_argument("--compass-reading must be variance or sd");
  o.compass_reading = *reading;
  o.sim.grid_step = a.number("grid-step", 1e-3, 1e3);
  o.target.return_radius = a.number("return-radius", 1e-6, 1e6);
  o.timings = !a.flag("no-timings");
  if (const std::string e = o.check(); !e.empty()) throw std::invalid_argument(e);
  return o;
}

Experiment bearingOnlyFieldsExperiment() {
  const BearingOnlyFieldsOptions d;
  Experiment e;
  e.name = "bon-fields";
  e.summary =
      "Schroeter & Newman 2008 section 4: homing vector fields of the bearing-only methods under landmark uncertainty";
  e.options = {
      {"trials", std::to_string(d.trials), "random landmark layouts per setting (Schroeter & Newman 2008: 400)", false},
      {"predsearch-trials", std::to_string(d.predsearch_trials),
       "of those, how many also run the 1-degree PredSearchEDA variants (~150x the time per vector)", false},
      {"seed", std::to_string(d.seed), "base seed of every simulation", false},
      {"methods", joined(d.methods), "comma-separated, among " + joined(bearingOnlyMethodNames()), false},
      {"sweeps", joined(d.sweeps), "comma-separated, among " + joined(bearingOnlySweepNames()), false},
      {"compass-reading", toString(d.compass_reading),
       "the paper's compass noise numbers: variance (square degrees, as printed) or sd (degrees)", false},
      {"grid-step", formatShort(d.sim.grid_step),
       "m, grid resolution over the 10 x 10 m area (Schroeter & Newman 2008: 0.2, i.e. 51 x 51 cells)", false},
      {"return-radius", formatShort(d.target.return_radius),
       "m: a walk along the field that ends this close to home has returned", false},
      {"no-timings", "false", "write every time as 0 (byte-identical output from run to run)", true},
  };
  // One unit per setting (sweep, value), each on one thread (units run side by side).
  e.units = [](const ExperimentArgs& a) {
    return static_cast<int>(bearingOnlyFieldsSettings(bearingOnlyFieldsOptions(a)).size());
  };
  e.run_unit = [](const ExperimentArgs& a, int unit, const JobContext& ctx) {
    BearingOnlyFieldsOptions o = bearingOnlyFieldsOptions(a);
    o.threads = 1;
    return bearingOnlyUnitText(runBearingOnlyFieldsSetting(o, static_cast<size_t>(unit), ctx));
  };
  e.report = [](const ExperimentArgs& a, const std::vector<std::string>& units) {
    const BearingOnlyFieldsOptions o = bearingOnlyFieldsOptions(a);
    const BearingOnlyFieldsResult r = parseBearingOnlyUnits(o, units);
    ExperimentOutput out;
    out.files.push_back({"bon-fields.csv", bearingOnlyFieldsCsv(r)});
    out.files.push_back({"bon-fields.json", bearingOnlyFieldsJson(r)});
    for (auto& f : bearingOnlyFieldsFigures(r, bearingOnlyExample(o))) out.files.push_back(std::move(f));
    out.summary = bearingOnlyFieldsSummary(r);
    return out;
  };
  return e;
}

}  // namespace hl
