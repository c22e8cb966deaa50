#include "experiments/bearing_only/bearing_only_fields.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>

#include "geometry/angles.h"
#include "homing/registry.h"
#include "jobs/parallel.h"

namespace hl {

std::vector<std::string> bearingOnlyMethodNames() {
  return {"alv", "predsearch", "predsearch-abs", "grad-aw", "grad-nw", "grad-kw"};
}

bool isBearingOnlySearchMethod(const std::string& name) { return name == "predsearch" || name == "predsearch-abs"; }

std::unique_ptr<HomingMethod> makeBearingOnlyMethod(const std::string& name, const HomingOptions& o) {
  const auto names = bearingOnlyMethodNames();
  if (std::find(names.begin(), names.end(), name) == names.end()) {
    std::string known;
    for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
    throw std::invalid_argument("method '" + name + "' is not a bearing-only method; known: " + known);
  }
  if (name != "predsearch-abs") return makeMethod(name, o);
  HomingOptions abs = o;
  abs.predsearch.cost = PredSearchCost::Absolute;
  return makeMethod("predsearch", abs);
}

std::string BearingOnlyFieldsOptions::check() const {
  std::ostringstream e;
  if (trials < 1 || trials > 1000000) e << "trials must be in [1, 1000000]; ";
  if (predsearch_trials < 0) e << "predsearch_trials must be >= 0; ";
  if (threads < 0) e << "threads must be >= 0; ";
  if (methods.empty()) e << "methods must not be empty; ";
  const auto known = bearingOnlyMethodNames();
  std::set<std::string> seen;
  for (const auto& m : methods) {
    if (std::find(known.begin(), known.end(), m) == known.end()) e << "methods: unknown method '" << m << "'; ";
    if (!seen.insert(m).second) e << "methods: '" << m << "' given twice; ";
  }
  if (sweeps.empty()) e << "sweeps must not be empty; ";
  const auto sweep_names = bearingOnlySweepNames();
  std::set<std::string> seen_sweeps;
  for (const auto& s : sweeps) {
    if (std::find(sweep_names.begin(), sweep_names.end(), s) == sweep_names.end())
      e << "sweeps: unknown sweep '" << s << "'; ";
    if (!seen_sweeps.insert(s).second) e << "sweeps: '" << s << "' given twice; ";
  }
  if (const std::string s = sim.check(); !s.empty()) e << "sim: " << s << "; ";
  if (const std::string s = target.check(); !s.empty()) e << "target: " << s << "; ";
  if (const std::string s = homing.check(); !s.empty()) e << "homing: " << s << "; ";
  std::string s = e.str();
  if (!s.empty()) s.resize(s.size() - 2);
  return s;
}

namespace {

// What one simulation gives one method.
struct MethodSim {
  bool ran = false;
  std::optional<double> ideal;         // rad
  std::optional<double> target;        // m
  std::optional<double> return_ratio;  // share
  long long failed = 0;                // grid vectors that failed
  long long vectors = 0;
  double seconds = 0.0;
};

// One task: the simulations 2k and 2k + 1 of a setting (a pair for the pairwise comparison).
struct TaskSlot {
  std::vector<std::vector<MethodSim>> sims;  // [sim in pair][method]
  std::vector<std::optional<double>> pair;   // [method], rad
  double seconds = 0.0;                      // the task's compute time (0 without timings)
};

struct Task {
  size_t setting = 0;  // index into the selected settings
  int first = 0;       // simulation index of the pair's first layout
  double cost = 0.0;
};

std::uint64_t simulationSeed(std::uint64_t base, const BearingOnlySetting& s, int index) {
  return SplitMixRng::mix(SplitMixRng::mix(base, bearingOnlySettingKey(s)), static_cast<std::uint64_t>(index));
}

// The simulations of one task: per layout the fields of the active methods and their
// measures, then the pairwise difference of the two layouts' fields.
TaskSlot simulatePair(const Task& task, const BearingOnlySetting& setting,
                      const std::vector<std::unique_ptr<HomingMethod>>& methods, const BearingOnlyFieldsOptions& o,
                      const VectorField& ideal, const JobContext& ctx) {
  const auto t0 = std::chrono::steady_clock::now();
  const size_t nm = methods.size();
  TaskSlot slot;
  std::vector<std::vector<std::optional<VectorField>>> fields;  // [sim in pair][method]
  for (int idx = task.first; idx < std::min(task.first + 2, o.trials); ++idx) {
    const std::uint64_t seed = simulationSeed(o.seed, setting, idx);
    const BearingOnlyScenario scenario = makeBearingOnlyScenario(setting.sim, SplitMixRng::mix(seed, 1));
    std::vector<const HomingMethod*> active;
    std::vector<size_t> active_index;
    for (size_t m = 0; m < nm; ++m)
      if (!isBearingOnlySearchMethod(o.methods[m]) || idx < o.predsearch_trials) {
        active.push_back(methods[m].get());
        active_index.push_back(m);
      }
    FieldTimes times;
    std::vector<VectorField> computed = computeFields(scenario, active, SplitMixRng::mix(seed, 2), &times, ctx);
    std::vector<MethodSim> sims(nm);
    std::vector<std::optional<VectorField>> by_method(nm);
    for (size_t a = 0; a < active.size(); ++a) {
      const size_t m = active_index[a];
      MethodSim& r = sims[m];
      const VectorField& f = computed[a];
      r.ran = true;
      r.vectors = times.evaluations;
      r.seconds = o.timings ? times.seconds[a] : 0.0;
      for (size_t c = 0; c < f.cells(); ++c)
        if (!f.direction[c] && ideal.direction[c]) ++r.failed;
      r.ideal = fieldDifference(f, ideal);
      if (const auto t = impliedTarget(f, {0, 0}, o.target)) {
        r.target = t->distance;
        r.return_ratio = t->return_ratio;
      }
      by_method[m] = std::move(computed[a]);
    }
    slot.sims.push_back(std::move(sims));
    fields.push_back(std::move(by_method));
  }
  slot.pair.resize(nm);
  if (fields.size() == 2)
    for (size_t m = 0; m < nm; ++m)
      if (fields[0][m] && fields[1][m]) slot.pair[m] = fieldDifference(*fields[0][m], *fields[1][m]);
  if (o.timings) slot.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return slot;
}

// The one implementation behind runBearingOnlyFields and runBearingOnlyFieldsSetting: every simulation pair
// of the given settings on o.threads threads, then per setting (in order) one row per method,
// summed in simulation order. A setting's rows depend only on (o, setting), not on which
// other settings run beside it.
BearingOnlyFieldsResult runSettings(const BearingOnlyFieldsOptions& o, const std::vector<BearingOnlySetting>& settings,
                                    const JobContext& ctx) {
  std::vector<std::unique_ptr<HomingMethod>> methods;
  for (const auto& name : o.methods) methods.push_back(makeBearingOnlyMethod(name, o.homing));
  const size_t nm = methods.size();
  const GridLayout grid = bearingOnlyGrid(o.sim);
  const VectorField ideal = idealField(grid, {0, 0});

  // Relative cost of one vector (per landmark) for the progress fraction: a 1-degree search
  // evaluates every landmark at 360 candidate directions.
  const double search_cost = kTwoPi / o.homing.predsearch.search_step * 1.5;
  std::vector<Task> tasks;
  for (size_t s = 0; s < settings.size(); ++s)
    for (int k = 0; k < o.trials; k += 2) {
      Task t{s, k, 0.0};
      for (int i = k; i < std::min(k + 2, o.trials); ++i)
        for (const auto& name : o.methods)
          if (!isBearingOnlySearchMethod(name) || i < o.predsearch_trials)
            t.cost += settings[s].sim.landmarks * (isBearingOnlySearchMethod(name) ? search_cost : 1.0);
      tasks.push_back(t);
    }
  double total_cost = 0.0;
  for (const auto& t : tasks) total_cost += t.cost;

  std::vector<TaskSlot> slots(tasks.size());
  std::mutex progress_mutex;
  double done_cost = 0.0;
  parallelFor(static_cast<int>(tasks.size()), o.threads, [&](int ti) {
    ctx.throwIfCancelled();
    const Task& task = tasks[static_cast<size_t>(ti)];
    const BearingOnlySetting& setting = settings[task.setting];
    TaskSlot& slot = slots[static_cast<size_t>(ti)];
    slot = simulatePair(task, setting, methods, o, ideal, ctx);
    std::lock_guard<std::mutex> lock(progress_mutex);
    done_cost += task.cost;
    ctx.report(total_cost > 0 ? done_cost / total_cost : 1.0, setting.sweep);
  });
  ctx.throwIfCancelled();

  BearingOnlyFieldsResult result;
  result.options = o;
  for (const auto& slot : slots) result.seconds += slot.seconds;
  for (size_t s = 0; s < settings.size(); ++s)
    for (size_t m = 0; m < nm; ++m) {
      BearingOnlyRow row;
      row.method = o.methods[m];
      row.sweep = settings[s].sweep;
      row.variable = settings[s].variable;
      row.value = settings[s].value;
      std::vector<double> ideal_deg, pair_deg, target_m, returns;
      long long failed = 0;
      for (size_t t = 0; t < tasks.size(); ++t) {
        if (tasks[t].setting != s) continue;
        for (const auto& sim : slots[t].sims) {
          const MethodSim& r = sim[m];
          if (!r.ran) continue;
          ++row.trials;
          if (r.ideal) ideal_deg.push_back(rad2deg(*r.ideal));
          if (r.target) target_m.push_back(*r.target);
          if (r.return_ratio) returns.push_back(*r.return_ratio);
          failed += r.failed;
          row.vectors += r.vectors;
          row.seconds += r.seconds;
        }
        if (slots[t].pair[m]) pair_deg.push_back(rad2deg(*slots[t].pair[m]));
      }
      row.ideal_deg = summarize(ideal_deg);
      row.pair_deg = summarize(pair_deg);
      row.target_m = summarize(target_m);
      row.return_ratio = mean(returns);
      row.failed_share = row.vectors > 0 ? static_cast<double>(failed) / static_cast<double>(row.vectors) : 0.0;
      result.rows.push_back(std::move(row));
    }
  return result;
}

void requireValid(const BearingOnlyFieldsOptions& o) {
  if (const std::string e = o.check(); !e.empty()) throw std::invalid_argument("bon-fields: " + e);
}

}  // namespace

std::vector<BearingOnlySetting> bearingOnlyFieldsSettings(const BearingOnlyFieldsOptions& o) {
  requireValid(o);
  std::vector<BearingOnlySetting> settings;
  for (const auto& name : o.sweeps)
    for (auto& s : bearingOnlySweep(name, o.sim, o.compass_reading)) settings.push_back(std::move(s));
  return settings;
}

BearingOnlyFieldsResult runBearingOnlyFields(const BearingOnlyFieldsOptions& o, const JobContext& ctx) {
  return runSettings(o, bearingOnlyFieldsSettings(o), ctx);
}

BearingOnlyFieldsResult runBearingOnlyFieldsSetting(const BearingOnlyFieldsOptions& o, size_t index,
                                                    const JobContext& ctx) {
  const std::vector<BearingOnlySetting> settings = bearingOnlyFieldsSettings(o);
  if (index >= settings.size())
    throw std::invalid_argument("bon-fields: setting " + std::to_string(index) + " is out of range (there are " +
                                std::to_string(settings.size()) + ")");
  return runSettings(o, {settings[index]}, ctx);
}

BearingOnlyExample bearingOnlyExample(const BearingOnlyFieldsOptions& o) {
  requireValid(o);
  BearingOnlyExample ex;
  const bool nw = std::find(o.methods.begin(), o.methods.end(), "grad-nw") != o.methods.end();
  ex.method = nw ? "grad-nw" : o.methods.front();
  BearingOnlySimOptions sim = o.sim;
  sim.landmarks = 20;
  sim.wrong_fraction = 0.3;
  sim.compass_sigma = 0.0;
  constexpr std::uint64_t kExampleStream = 2;  // Schroeter & Newman 2008 Fig. 2; settings use hashed keys
  const std::uint64_t seed = SplitMixRng::mix(o.seed, kExampleStream);
  ex.scenario = makeBearingOnlyScenario(sim, SplitMixRng::mix(seed, 1));
  const auto method = makeBearingOnlyMethod(ex.method, o.homing);
  ex.field = computeFields(ex.scenario, {method.get()}, SplitMixRng::mix(seed, 2)).front();
  return ex;
}

}  // namespace hl
