#include "experiments/bearing_only/bearing_only_fields_report.h"

#include <algorithm>
#include <functional>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "eval/plots.h"
#include "eval/result_json.h"
#include "geometry/angles.h"
#include "hominglab/version.h"
#include "util/csv.h"
#include "util/number_format.h"

namespace hl {

namespace {

using Json = nlohmann::ordered_json;

std::string opt(const std::optional<Summary>& s, double Summary::*field, int decimals) {
  return s ? formatFixed((*s).*field, decimals) : "";
}

double usPerVector(const BearingOnlyRow& r) {
  return r.vectors > 0 ? r.seconds / static_cast<double>(r.vectors) * 1e6 : 0.0;
}

std::string axisLabel(const std::string& variable) {
  if (variable == "landmarks") return "number of landmarks";
  if (variable == "compass_sd_deg") return "compass noise standard deviation (deg)";
  if (variable == "compass_variance_deg2") return "compass noise variance (deg^2)";
  if (variable == "wrong_percent") return "wrong correspondences (%)";
  return variable;
}

std::string sweepTitle(const std::string& sweep, CompassReading reading) {
  if (sweep == "landmarks") return "no compass error, correct matches";
  if (sweep == "compass") return "25 landmarks, correct matches";
  if (sweep == "wrong") return "25 landmarks, no compass error";
  if (sweep == "wrong-compass10")
    return reading == CompassReading::Sd ? "25 landmarks, compass noise sd 10 deg"
                                         : "25 landmarks, compass noise variance 10 deg^2 (sd 3.2 deg)";
  return sweep;
}

std::vector<const BearingOnlyRow*> rowsOf(const BearingOnlyFieldsResult& r, const std::string& sweep,
                                          const std::string& method) {
  std::vector<const BearingOnlyRow*> out;
  for (const auto& row : r.rows)
    if (row.sweep == sweep && row.method == method) out.push_back(&row);
  return out;
}

// One series per method of `field` (ideal, pair or target) against the swept value.
LinePlot sweepPlot(const BearingOnlyFieldsResult& r, const std::string& sweep,
                   std::optional<Summary> BearingOnlyRow::*field, const std::string& title,
                   const std::string& y_label) {
  LinePlot p;
  p.title = title;
  p.y_label = y_label;
  for (const auto& m : r.options.methods) {
    PlotSeries s;
    s.name = m;
    for (const BearingOnlyRow* row : rowsOf(r, sweep, m)) {
      p.x_label = axisLabel(row->variable);
      const auto& v = row->*field;
      if (!v) continue;
      s.x.push_back(row->value);
      s.y.push_back(v->mean);
      s.error.push_back(v->sd);
    }
    if (!s.x.empty()) p.series.push_back(std::move(s));
  }
  return p;
}

// Each sweep's methods ordered by their mean difference to the ideal field at its last value.
std::map<std::string, std::vector<const BearingOnlyRow*>> rankings(const BearingOnlyFieldsResult& r) {
  std::map<std::string, std::vector<const BearingOnlyRow*>> out;
  for (const auto& sweep : r.options.sweeps) {
    std::vector<const BearingOnlyRow*> last;
    for (const auto& m : r.options.methods) {
      const auto rows = rowsOf(r, sweep, m);
      if (!rows.empty() && rows.back()->ideal_deg) last.push_back(rows.back());
    }
    std::stable_sort(last.begin(), last.end(), [](const BearingOnlyRow* a, const BearingOnlyRow* b) {
      return a->ideal_deg->mean < b->ideal_deg->mean;
    });
    out[sweep] = last;
  }
  return out;
}

// Mean time per vector of each method over all settings (us).
std::map<std::string, double> speeds(const BearingOnlyFieldsResult& r) {
  std::map<std::string, double> seconds, vectors, out;
  for (const auto& row : r.rows) {
    seconds[row.method] += row.seconds;
    vectors[row.method] += static_cast<double>(row.vectors);
  }
  for (const auto& [m, s] : seconds) out[m] = vectors[m] > 0 ? s / vectors[m] * 1e6 : 0.0;
  return out;
}

// PredSearchEDA's time per vector over the gradient methods' mean; nullopt without both.
std::optional<double> searchOverGradient(const std::map<std::string, double>& us) {
  double grad = 0, search = 0;
  int ng = 0, ns = 0;
  for (const auto& [m, t] : us) {
    if (m.rfind("grad-", 0) == 0) grad += t, ++ng;
    if (isBearingOnlySearchMethod(m)) search += t, ++ns;
  }
  if (ng == 0 || ns == 0 || !(grad > 0)) return std::nullopt;
  return (search / ns) / (grad / ng);
}

}  // namespace

std::vector<std::string> bearingOnlyFieldsCsvColumns() {
  return {"method",         "sweep",           "variable",         "value",         "trials",
          "ideal_mean_deg", "ideal_sd_deg",    "ideal_median_deg", "ideal_p90_deg", "pairs",
          "pair_mean_deg",  "pair_sd_deg",     "pair_median_deg",  "pair_p90_deg",  "target_mean_m",
          "target_sd_m",    "target_median_m", "target_p90_m",     "return_ratio",  "failed_share",
          "vectors",        "seconds",         "us_per_vector"};
}

std::string bearingOnlyFieldsCsv(const BearingOnlyFieldsResult& r) {
  std::ostringstream out;
  const auto cols = bearingOnlyFieldsCsvColumns();
  for (size_t k = 0; k < cols.size(); ++k) out << (k ? "," : "") << cols[k];
  out << "\n";
  for (const auto& row : r.rows) {
    out << csvEscape(row.method) << "," << csvEscape(row.sweep) << "," << csvEscape(row.variable) << ","
        << formatShort(row.value) << "," << row.trials << ",";
    out << opt(row.ideal_deg, &Summary::mean, 3) << "," << opt(row.ideal_deg, &Summary::sd, 3) << ","
        << opt(row.ideal_deg, &Summary::median, 3) << "," << opt(row.ideal_deg, &Summary::p90, 3) << ",";
    out << (row.pair_deg ? row.pair_deg->n : 0) << "," << opt(row.pair_deg, &Summary::mean, 3) << ","
        << opt(row.pair_deg, &Summary::sd, 3) << "," << opt(row.pair_deg, &Summary::median, 3) << ","
        << opt(row.pair_deg, &Summary::p90, 3) << ",";
    out << opt(row.target_m, &Summary::mean, 4) << "," << opt(row.target_m, &Summary::sd, 4) << ","
        << opt(row.target_m, &Summary::median, 4) << "," << opt(row.target_m, &Summary::p90, 4) << ",";
    out << formatFixed(row.return_ratio, 4) << "," << formatFixed(row.failed_share, 6) << "," << row.vectors << ","
        << formatFixed(row.seconds, 3) << "," << formatFixed(usPerVector(row), 3) << "\n";
  }
  return out.str();
}

std::string bearingOnlyFieldsJson(const BearingOnlyFieldsResult& r) {
  const BearingOnlyFieldsOptions& o = r.options;
  Json j;
  j["experiment"] = "bon-fields";
  j["source"] = "Schroeter & Newman 2008 section 4 (docs/evaluation.md item 3)";
  j["program"] = "hominglab";
  j["version"] = kVersion;
  j["seed"] = o.seed;
  j["options"] = {{"trials", o.trials},
                  {"predsearch_trials", o.predsearch_trials},
                  {"methods", o.methods},
                  {"sweeps", o.sweeps},
                  {"compass_reading", toString(o.compass_reading)},
                  {"sim",
                   {{"landmark_distance_m", {o.sim.min_distance, o.sim.max_distance}},
                    {"grid_size_m", o.sim.grid_size},
                    {"grid_step_m", o.sim.grid_step},
                    {"grid_cells", bearingOnlyGrid(o.sim).nx}}},
                  {"target",
                   {{"start_stride", o.target.start_stride},
                    {"step_m", o.target.step},
                    {"min_step_m", o.target.min_step},
                    {"max_steps", o.target.max_steps},
                    {"return_radius_m", o.target.return_radius}}},
                  {"predsearch",
                   {{"search_step_deg", rad2deg(o.homing.predsearch.search_step)},
                    {"delta_m", o.homing.predsearch.delta},
                    {"distance_m", o.homing.predsearch.distance}}},
                  {"gradient", {{"kernel_k_deg", rad2deg(o.homing.gradient.kernel_k)}}},
                  {"timings", o.timings}};
  // No thread count: the results do not depend on it, and units of one run may have run on
  // several machines. seconds: compute time summed over the settings (BearingOnlyFieldsResult).
  j["run"] = {{"seconds", r.seconds}};
  Json rows = Json::array();
  for (const auto& row : r.rows)
    rows.push_back({{"method", row.method},
                    {"sweep", row.sweep},
                    {"variable", row.variable},
                    {"value", row.value},
                    {"trials", row.trials},
                    {"ideal_deg", summaryJson(row.ideal_deg)},
                    {"pair_deg", summaryJson(row.pair_deg)},
                    {"target_m", summaryJson(row.target_m)},
                    {"return_ratio", row.return_ratio},
                    {"failed_share", row.failed_share},
                    {"vectors", row.vectors},
                    {"seconds", row.seconds},
                    {"us_per_vector", usPerVector(row)}});
  j["results"] = rows;
  Json ranks = Json::object();
  for (const auto& [sweep, list] : rankings(r)) {
    Json l = Json::array();
    for (const BearingOnlyRow* row : list)
      l.push_back({{"method", row->method}, {"ideal_mean_deg", row->ideal_deg->mean}});
    ranks[sweep] = {{"value", list.empty() ? 0.0 : list.front()->value}, {"by_ideal_mean", l}};
  }
  j["rankings_at_last_value"] = ranks;
  const auto us = speeds(r);
  j["us_per_vector"] = us;
  const auto ratio = searchOverGradient(us);
  j["predsearch_over_gradient_time"] = ratio ? Json(*ratio) : Json(nullptr);
  return j.dump(2) + "\n";
}

std::vector<ExperimentFile> bearingOnlyFieldsFigures(const BearingOnlyFieldsResult& r, const BearingOnlyExample& ex) {
  std::vector<ExperimentFile> files;
  const std::string y = "average angular difference (deg)";
  std::vector<LinePlot> targets;
  for (const auto& sweep : r.options.sweeps) {
    const LinePlot pair =
        sweepPlot(r, sweep, &BearingOnlyRow::pair_deg, "pairwise: " + sweepTitle(sweep, r.options.compass_reading), y);
    const LinePlot ideal =
        sweepPlot(r, sweep, &BearingOnlyRow::ideal_deg, "vs ideal: " + sweepTitle(sweep, r.options.compass_reading), y);
    files.push_back({"bon-fields-" + sweep + ".svg", linePlotsSvg({pair, ideal}, 1)});
    targets.push_back(sweepPlot(r, sweep, &BearingOnlyRow::target_m,
                                "implied target: " + sweepTitle(sweep, r.options.compass_reading),
                                "distance to home (m)"));
  }
  files.push_back({"bon-fields-target.svg", linePlotsSvg(targets, 2)});

  QuiverPlot layout, field;
  layout.title = "landmarks (squares: wrong matches), grid dashed";
  for (size_t k = 0; k < ex.scenario.landmarks.size(); ++k) layout.points.push_back(ex.scenario.landmarks[k].head<2>());
  layout.marked.assign(layout.points.size(), false);
  for (size_t k = 0; k < ex.scenario.home.wrong.size(); ++k)
    if (ex.scenario.home.wrong[k]) layout.marked[static_cast<size_t>(ex.scenario.home.home_landmark[k])] = true;
  layout.home = Eigen::Vector2d(0, 0);
  const double reach = ex.scenario.options.max_distance;
  layout.extent = Eigen::AlignedBox2d(Eigen::Vector2d(-reach, -reach), Eigen::Vector2d(reach, reach));
  const GridLayout& g = ex.field.grid;
  layout.area = Eigen::AlignedBox2d(g.origin, g.position({g.nx - 1, g.ny - 1}));
  field.title = ex.method + " field, " + std::to_string(ex.scenario.landmarks.size()) + " landmarks, 30 % wrong";
  field.field = ex.field;
  field.stride = 2;
  field.home = Eigen::Vector2d(0, 0);
  files.push_back({"bon-fields-example.svg", quiverPlotsSvg({layout, field}, 2)});
  return files;
}

std::string bearingOnlyFieldsSummary(const BearingOnlyFieldsResult& r) {
  std::ostringstream out;
  auto pad = [](std::string s, size_t w) { return s.size() >= w ? s + " " : s + std::string(w - s.size(), ' '); };
  // One table per sweep: rows are the swept values, columns the methods.
  auto table = [&](const std::string& title, const std::function<std::string(const BearingOnlyRow&)>& cell) {
    out << title << "\n";
    for (const auto& sweep : r.options.sweeps) {
      out << pad(sweep, 18);
      for (const auto& m : r.options.methods) out << pad(m, 15);
      out << "\n";
      const auto first = rowsOf(r, sweep, r.options.methods.front());
      for (size_t k = 0; k < first.size(); ++k) {
        out << pad(formatShort(first[k]->value), 18);
        for (const auto& m : r.options.methods) {
          const auto rows = rowsOf(r, sweep, m);
          out << pad(k < rows.size() ? cell(*rows[k]) : "-", 15);
        }
        out << "\n";
      }
    }
  };
  table("bon-fields: difference to the ideal field, mean over simulations (deg)", [](const BearingOnlyRow& row) {
    return row.ideal_deg ? formatFixed(row.ideal_deg->mean, 2) : std::string("-");
  });
  table("\nimplied target: distance from home, median over simulations (m)", [](const BearingOnlyRow& row) {
    return row.target_m ? formatFixed(row.target_m->median, 3) : std::string("-");
  });
  out << "\n";
  for (const auto& [sweep, list] : rankings(r)) {
    if (list.empty()) continue;
    out << "best to worst at " << sweep << " = " << formatShort(list.front()->value) << ":";
    for (const BearingOnlyRow* row : list) out << " " << row->method << " " << formatFixed(row->ideal_deg->mean, 1);
    out << "\n";
  }
  if (r.options.timings) {
    const auto us = speeds(r);
    out << "time per vector (us):";
    for (const auto& m : r.options.methods) out << " " << m << " " << formatFixed(us.at(m), 2);
    if (const auto ratio = searchOverGradient(us)) out << "; predsearch / gradient = " << formatFixed(*ratio, 0) << "x";
    out << "\ncompute time " << formatFixed(r.seconds, 1) << " s (summed over the settings)\n";
  }
  return out.str();
}

}  // namespace hl
