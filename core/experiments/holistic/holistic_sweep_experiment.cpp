#include "experiments/holistic/holistic_sweep_experiment.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "experiments/experiment_options.h"
#include "geometry/angles.h"
#include "sim/illumination.h"
#include "util/number_format.h"
#include "util/option_builders.h"

namespace hl {

namespace {

HolisticSweepOptions sweepOptions(const ExperimentArgs& a) {
  HolisticSweepOptions o = readExperimentOptions(holisticSweepOptionTable(), a, HolisticSweepOptions{});
  if (const std::string e = o.check(); !e.empty()) throw std::invalid_argument(e);
  return o;
}

std::string cell(double rad) { return std::isfinite(rad) ? formatFixed(rad2deg(rad), 1) : "-"; }

// Right-aligned in `width` characters (never cut).
std::string rightAligned(const std::string& t, size_t width) {
  return std::string(width > t.size() ? width - t.size() : 0, ' ') + t;
}

// Per method a block: AAE (return ratio) for every width (rows) and light (columns).
std::string summary(const HolisticSweepOptions& o, const std::vector<SweepRow>& rows) {
  std::ostringstream s;
  s << "AAE in degrees (return ratio) on room-grid panoramas, home at the grid's centre, every " << o.cell_stride
    << ". cell\n";
  for (const auto& m : o.methods) {
    s << m << "\n  width";
    for (const auto& l : o.lights) s << "  " << rightAligned(l, 13);
    s << "\n";
    for (int w : o.widths) {
      s << "  " << rightAligned(std::to_string(w), 5);
      for (const auto& l : o.lights) {
        const auto it = std::find_if(rows.begin(), rows.end(),
                                     [&](const SweepRow& r) { return r.width == w && r.light == l && r.method == m; });
        std::string t = it == rows.end() ? "?" : cell(it->aae) + " (" + formatFixed(it->return_ratio, 2) + ")";
        s << "  " << rightAligned(t, 13);
      }
      s << "\n";
    }
  }
  return s.str();
}

std::string json(const std::vector<SweepRow>& rows) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const SweepRow& r : rows)
    list.push_back({{"width", r.width},
                    {"light", r.light},
                    {"method", r.method},
                    {"cells", r.cells},
                    {"failed", r.failed},
                    {"aae_deg", std::isfinite(r.aae) ? nlohmann::ordered_json(rad2deg(r.aae)) : nullptr},
                    {"median_deg", std::isfinite(r.median) ? nlohmann::ordered_json(rad2deg(r.median)) : nullptr},
                    {"return_ratio", r.return_ratio},
                    {"catchment_cells", r.catchment_cells}});
  return nlohmann::ordered_json{{"experiment", "holistic-sweep"}, {"rows", list}}.dump(2) + "\n";
}

}  // namespace

const OptionTable<HolisticSweepOptions>& holisticSweepOptionTable() {
  static const OptionTable<HolisticSweepOptions> table = [] {
    OptionTable<HolisticSweepOptions> t;
    OptionTableBuilder<HolisticSweepOptions> b(t, "holistic-sweep");
    b.textAs(
        "widths",
        [](const HolisticSweepOptions& o) {
          std::vector<std::string> v;
          for (int w : o.widths) v.push_back(std::to_string(w));
          return joinItemList(v);
        },
        [](HolisticSweepOptions& o, const std::string& text) {
          o.widths.clear();
          for (const auto& x : parseItemList(text)) {
            const auto v = parseInteger(x);
            if (!v || *v < 72 || *v > 1440 || *v % 72 != 0)
              throw std::invalid_argument("'" + x + "' is not a multiple of 72 from 72 to 1440");
            o.widths.push_back(static_cast<int>(*v));
          }
        },
        {.help = "panorama widths in columns (multiples of 72; height 75/360 of the width)"});
    b.textAs(
        "lights", [](const HolisticSweepOptions& o) { return joinItemList(o.lights); },
        [](HolisticSweepOptions& o, const std::string& text) {
          o.lights = parseItemList(text);
          for (const auto& l : o.lights)
            if (!illuminationByName(l))
              throw std::invalid_argument("unknown light '" + l + "' (known: " + joinItemList(illuminationNames()) +
                                          ")");
        },
        {.help = "light changes of the current views, among " + joinItemList(illuminationNames())});
    b.textAs(
        "methods", [](const HolisticSweepOptions& o) { return joinItemList(o.methods); },
        [](HolisticSweepOptions& o, const std::string& text) { o.methods = parseItemList(text); },
        {.help = "homing methods with a direction (docs/methods.md)"});
    b.integer("cell-stride", HL_OPTION(o.cell_stride),
              {.help = "every n-th cell of room-grid's 10 x 17 grid in each direction"}, 1, 8);
    return t;
  }();
  return table;
}

Experiment holisticSweepExperiment() {
  Experiment e;
  e.name = "holistic-sweep";
  e.summary =
      "correspondence and whole-image methods over view width and light change (Zeil et al. 2003; Möller et al. "
      "2010): AAE and return ratio on rendered room-grid panoramas";
  e.options = optionValues(holisticSweepOptionTable(), HolisticSweepOptions{});
  e.units = [](const ExperimentArgs& a) { return sweepOptions(a).units(); };
  e.run_unit = [](const ExperimentArgs& a, int unit, const JobContext& ctx) {
    return sweepRowsCsv(runHolisticSweepUnit(sweepOptions(a), unit, ctx), false);
  };
  e.report = [](const ExperimentArgs& a, const std::vector<std::string>& units) {
    const HolisticSweepOptions o = sweepOptions(a);
    std::vector<SweepRow> rows;
    for (const auto& u : units)
      for (SweepRow& r : parseSweepRows(u)) rows.push_back(std::move(r));
    ExperimentOutput out;
    out.files.push_back({"holistic-sweep.csv", sweepRowsCsv(rows, true)});
    out.files.push_back({"holistic-sweep.json", json(rows)});
    out.summary = summary(o, rows);
    return out;
  };
  return e;
}

}  // namespace hl
