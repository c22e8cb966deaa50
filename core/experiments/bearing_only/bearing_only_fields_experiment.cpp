#include "experiments/bearing_only/bearing_only_fields_experiment.h"

#include <algorithm>
#include <climits>
#include <stdexcept>

#include "experiments/bearing_only/bearing_only_fields_report.h"
#include "experiments/bearing_only/bearing_only_fields_units.h"
#include "experiments/experiment_options.h"
#include "util/number_format.h"
#include "util/option_builders.h"

namespace hl {

const OptionTable<BearingOnlyFieldsOptions>& bearingOnlyFieldsOptionTable() {
  static const OptionTable<BearingOnlyFieldsOptions> table = [] {
    OptionTable<BearingOnlyFieldsOptions> t;
    OptionTableBuilder<BearingOnlyFieldsOptions> b(t, "bon-fields");
    b.integer("trials", HL_OPTION(o.trials),
              {.help = "random landmark layouts per setting", .source = "Schroeter & Newman 2008: 400"}, 1, 1000000);
    b.integer("predsearch-trials", HL_OPTION(o.predsearch_trials),
              {.help = "of those, how many also run the 1-degree PredSearchEDA variants (~150x the time per vector)"},
              0, 1000000);
    b.integer("seed", HL_OPTION(o.seed), {.help = "base seed of every simulation"}, 0, LLONG_MAX);
    const auto list = [](auto member, const std::vector<std::string>& known) {
      return std::pair{
          [member](const BearingOnlyFieldsOptions& o) { return joinItemList(member(o)); },
          [member, known](BearingOnlyFieldsOptions& o, const std::string& text) {
            member(o) = parseItemList(text);
            for (const auto& x : member(o))
              if (std::find(known.begin(), known.end(), x) == known.end())
                throw std::invalid_argument("unknown item '" + x + "' (known: " + joinItemList(known) + ")");
          }};
    };
    const auto [mf, mp] = list(HL_OPTION(o.methods), bearingOnlyMethodNames());
    b.textAs("methods", mf, mp, {.help = "comma-separated, among " + joinItemList(bearingOnlyMethodNames())});
    const auto [sf, sp] = list(HL_OPTION(o.sweeps), bearingOnlySweepNames());
    b.textAs("sweeps", sf, sp, {.help = "comma-separated, among " + joinItemList(bearingOnlySweepNames())});
    b.enumeration("compass-reading", HL_OPTION(o.compass_reading), compassReadingFromString,
                  {toString(CompassReading::Variance), toString(CompassReading::Sd)},
                  {.help = "the paper's compass noise numbers: variance (square degrees, as printed) or sd (degrees)"});
    b.metres("grid-step", HL_OPTION(o.sim.grid_step),
             {.help = "grid resolution over the 10 x 10 m area",
              .source = "Schroeter & Newman 2008: 0.2, i.e. "
                        "51 x 51 cells"},
             1e-3, 1e3);
    b.metres("return-radius", HL_OPTION(o.target.return_radius),
             {.help = "a walk along the field that ends this close to home has returned"}, 1e-6, 1e6);
    b.flagAs(
        "no-timings", [](const BearingOnlyFieldsOptions& o) { return !o.timings; },
        [](BearingOnlyFieldsOptions& o, bool no_timings) { o.timings = !no_timings; },
        {.help = "write every time as 0 (byte-identical output from run to run)"});
    return t;
  }();
  return table;
}

BearingOnlyFieldsOptions bearingOnlyFieldsOptions(const ExperimentArgs& a) {
  BearingOnlyFieldsOptions o = readExperimentOptions(bearingOnlyFieldsOptionTable(), a, BearingOnlyFieldsOptions{});
  o.threads = a.threads;
  if (const std::string e = o.check(); !e.empty()) throw std::invalid_argument(e);
  return o;
}

Experiment bearingOnlyFieldsExperiment() {
  Experiment e;
  e.name = "bon-fields";
  e.summary =
      "Schroeter & Newman 2008 section 4: homing vector fields of the bearing-only methods under landmark uncertainty";
  e.options = optionValues(bearingOnlyFieldsOptionTable(), BearingOnlyFieldsOptions{});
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
