// Running unit-based experiments whole, resumed from a journal, or in shards, and joining
// the shards (experiments.h).
#include <atomic>
#include <set>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "experiments/experiments.h"
#include "hominglab/version.h"
#include "jobs/parallel.h"
#include "util/journal.h"

namespace hl {

namespace {

constexpr const char* kShardKind = "hominglab-experiment-shard";

void requireUnits(const Experiment& e) {
  if (!e.byUnits() || !e.run_unit || !e.report)
    throw std::invalid_argument("experiment " + e.name + " is not made of independent units; it cannot be sharded");
}

// Runs the units u in [0, n) with u mod shards == shard that the journal does not hold yet;
// returns every selected unit's rows (journalled ones included), by unit.
std::map<int, std::string> runUnits(const Experiment& e, const ExperimentArgs& a, int shard, int shards,
                                    Journal* journal, const JobContext& ctx) {
  const int n = e.units(a);
  std::map<int, std::string> rows;
  std::vector<int> todo;
  for (int u = shard; u < n; u += shards) {
    if (journal && journal->has(u)) continue;
    todo.push_back(u);
  }
  if (journal)
    for (const auto& [u, text] : journal->done())
      if (u >= 0 && u < n && u % shards == shard) rows[static_cast<int>(u)] = text;
  const size_t selected = rows.size() + todo.size();
  std::vector<std::string> fresh(todo.size());
  std::atomic<size_t> finished{rows.size()};
  const JobContext unit_ctx = ctx.cancelOnly();
  parallelFor(static_cast<int>(todo.size()), a.threads, [&](int k) {
    ctx.throwIfCancelled();
    const int u = todo[static_cast<size_t>(k)];
    fresh[static_cast<size_t>(k)] = e.run_unit(a, u, unit_ctx);
    if (journal) journal->record(u, fresh[static_cast<size_t>(k)]);
    const size_t f = ++finished;
    ctx.report(static_cast<double>(f) / static_cast<double>(selected),
               std::to_string(f) + " of " + std::to_string(selected) + " units");
  });
  for (size_t k = 0; k < todo.size(); ++k) rows[todo[k]] = std::move(fresh[k]);
  return rows;
}

}  // namespace

std::string argsJson(const ExperimentArgs& a) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [k, v] : a.values) j[k] = v;  // std::map: sorted keys
  return j.dump();
}

ExperimentOutput runExperiment(const Experiment& e, const ExperimentArgs& a, Journal* journal, const JobContext& ctx) {
  if (!e.byUnits()) return e.run(a, ctx);
  requireUnits(e);
  const auto rows = runUnits(e, a, 0, 1, journal, ctx);
  ctx.throwIfCancelled();
  std::vector<std::string> ordered;
  for (auto& [u, text] : rows) ordered.push_back(text);
  return e.report(a, ordered);
}

std::string runExperimentShard(const Experiment& e, const ExperimentArgs& a, int shard, int shards, Journal* journal,
                               const JobContext& ctx) {
  requireUnits(e);
  if (shards < 1 || shard < 0 || shard >= shards)
    throw std::invalid_argument("--shard: " + std::to_string(shard + 1) + "/" + std::to_string(shards) +
                                " is not K/N with 1 <= K <= N");
  const auto rows = runUnits(e, a, shard, shards, journal, ctx);
  ctx.throwIfCancelled();
  nlohmann::json units = nlohmann::json::object();
  for (const auto& [u, text] : rows) units[std::to_string(u)] = text;
  const nlohmann::json j{{"kind", kShardKind},   {"program", std::string("hominglab-cli ") + kVersion},
                         {"experiment", e.name}, {"args", nlohmann::json::parse(argsJson(a))},
                         {"shard", shard + 1},   {"shards", shards},
                         {"units", units}};
  return j.dump(1) + "\n";
}

ExperimentOutput mergeExperimentShards(const std::vector<std::pair<std::string, std::string>>& files,
                                       const std::function<const Experiment*(const std::string&)>& lookup) {
  if (files.empty()) throw std::invalid_argument("merge: no shard files given");
  const Experiment* e = nullptr;
  ExperimentArgs args;
  std::string args_text, first_file, program;
  int shards = 0;
  std::set<int> shard_seen;
  std::map<int, std::string> rows;
  for (const auto& [file, text] : files) {
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(text);
    } catch (const nlohmann::json::exception& ex) {
      throw std::invalid_argument(file + ": not a shard file (" + ex.what() + ")");
    }
    try {
      if (!j.is_object() || j.value("kind", "") != kShardKind)
        throw std::invalid_argument("not an experiment shard file (kind is not " + std::string(kShardKind) + ")");
      const std::string name = j.at("experiment").get<std::string>();
      const std::string this_args = j.at("args").dump();
      const int k = j.at("shard").get<int>(), n = j.at("shards").get<int>();
      if (!e) {
        e = lookup(name);
        if (!e) throw std::invalid_argument("unknown experiment '" + name + "'");
        requireUnits(*e);
        args_text = this_args;
        first_file = file;
        program = j.value("program", "");
        shards = n;
        for (const auto& [key, value] : j.at("args").items()) args.values[key] = value.get<std::string>();
      } else if (name != e->name) {
        throw std::invalid_argument("experiment '" + name + "' differs from " + first_file + " ('" + e->name + "')");
      } else if (this_args != args_text) {
        throw std::invalid_argument("options differ from " + first_file + "'s");
      } else if (j.value("program", "") != program) {
        throw std::invalid_argument("written by " + j.value("program", std::string("?")) + ", " + first_file + " by " +
                                    program + ": rerun all shards with one version");
      } else if (n != shards) {
        throw std::invalid_argument("shards: " + std::to_string(n) + ", " + first_file + " says " +
                                    std::to_string(shards));
      }
      if (k < 1 || k > n)
        throw std::invalid_argument("shard " + std::to_string(k) + " is not in 1.." + std::to_string(n));
      if (!shard_seen.insert(k).second) throw std::invalid_argument("shard " + std::to_string(k) + " given twice");
      const int n_units = e->units(args);
      for (const auto& [key, value] : j.at("units").items()) {
        size_t used = 0;
        int u = -1;
        try {
          u = std::stoi(key, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        if (used != key.size() || u < 0 || u >= n_units)
          throw std::invalid_argument("unit '" + key + "' is not in 0.." + std::to_string(n_units - 1));
        if (u % n != k - 1)
          throw std::invalid_argument("unit " + key + " does not belong to shard " + std::to_string(k));
        rows[u] = value.get<std::string>();
      }
    } catch (const nlohmann::json::exception& ex) {
      throw std::invalid_argument(file + ": malformed shard file (" + ex.what() + ")");
    } catch (const std::exception& ex) {
      throw std::invalid_argument(file + ": " + ex.what());
    }
  }
  const int n = e->units(args);
  std::string missing;
  int missing_count = 0;
  for (int u = 0; u < n; ++u)
    if (!rows.count(u) && ++missing_count <= 10) missing += (missing.empty() ? "" : ", ") + std::to_string(u);
  if (missing_count > 0)
    throw std::invalid_argument("merge: " + std::to_string(missing_count) + " of " + std::to_string(n) +
                                " units missing (" + missing + (missing_count > 10 ? ", ..." : "") +
                                "); give every shard 1.." + std::to_string(shards));
  std::vector<std::string> ordered;
  for (auto& [u, text] : rows) ordered.push_back(text);
  return e->report(args, ordered);
}

}  // namespace hl
