// hominglab-cli merge --out DIR FILES...: joins the shards of a run spread over machines
// (--shard K/N). Experiment shards (NAME-shard-K-of-N.json) become the experiment's usual
// files; field shards (the CSVs of `field --shard`) become one field.csv, field.json and,
// with --plot, the quiver plots. Every shard must be present exactly once.
#include <algorithm>
#include <fstream>
#include <map>
#include <ostream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "dataset/image_io.h"
#include "dataset/load.h"
#include "eval/field_option_tables.h"
#include "eval/field_report.h"
#include "experiments/experiments.h"
#include "parse.h"
#include "util/atomic_file.h"
#include "util/output_path.h"

namespace hl::cli {

namespace {

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument(path + ": cannot read");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

int mergeExperiments(const std::vector<std::string>& files, const std::string& out_dir, bool print_json, Io io) {
  const JobContext ctx(io.cancel, {});
  std::vector<std::pair<std::string, std::string>> texts;
  for (const auto& f : files) {
    ctx.throwIfCancelled();
    texts.emplace_back(f, readFile(f));
  }
  const ExperimentOutput out = mergeExperimentShards(texts);
  ctx.throwIfCancelled();  // the last point where an interruption leaves nothing written
  writeExperimentOutput(out_dir, out);
  if (print_json) {
    io.out << experimentOutputJson(out, {{"merged_shards", files.size()}, {"out", out_dir}});
    return kExitOk;
  }
  io.out << out.summary << "merged " << files.size() << " shards; wrote " << out.files.size() << " files to " << out_dir
         << "\n";
  return kExitOk;
}

std::string safeName(std::string s) {
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_') c = '_';
  return s;
}

// Each field shard's JSON (beside its CSV) must carry one run's fingerprint, and the shards
// K/N must be 1..N, each once. Returns the run's return-ratio options (for `rr` not given).
ReturnRatioOptions checkFieldShards(const std::vector<std::string>& files) {
  std::string fingerprint, first;
  int count = 0;
  std::set<int> seen;
  nlohmann::json rr;
  for (const auto& f : files) {
    const std::string json_file = std::filesystem::path(f).replace_extension(".json").string();
    nlohmann::json options;
    try {
      options = nlohmann::json::parse(readFile(json_file)).at("options");
    } catch (const nlohmann::json::exception& e) {
      throw std::invalid_argument(json_file + ": not the JSON of a field shard (" + e.what() + ")");
    }
    const std::string fp = options.value("fingerprint", "");
    const std::string shard = options.value("shard", "1/1");
    const auto [k, n] = parseShard(shard, json_file + ": shard");
    if (first.empty()) {
      first = json_file;
      fingerprint = fp;
      count = n;
      rr = options.value("return_ratio", nlohmann::json::object());
    } else if (fp != fingerprint) {
      throw std::invalid_argument(json_file + ": a run with other options or homes than " + first);
    } else if (n != count) {
      throw std::invalid_argument(json_file + ": shard " + shard + ", but " + first +
                                  " has N = " + std::to_string(count));
    }
    if (!seen.insert(k).second) throw std::invalid_argument(json_file + ": shard " + shard + " given twice");
  }
  if (static_cast<int>(seen.size()) != count)
    throw std::invalid_argument("merge: " + std::to_string(seen.size()) + " of " + std::to_string(count) +
                                " field shards given; a shard is missing");
  ReturnRatioOptions o;
  if (rr.contains("step_m")) o.step = rr["step_m"].get<double>();
  if (rr.contains("radius_m")) o.radius = rr["radius_m"].get<double>();
  if (rr.contains("max_steps")) o.max_steps = rr["max_steps"].get<int>();
  return o;
}

int mergeFields(const std::vector<std::string>& files, const std::string& dataset, const LoadFlags& load, bool plot,
                bool print_json, ReturnRatioOptions rr, const std::string& out_dir, Io io) {
  if (dataset.empty())
    throw CLI::ValidationError("--dataset", "merging field shards needs the dataset they were run on");
  const ReturnRatioOptions recorded = checkFieldShards(files);
  if (!rr.step) rr.step = recorded.step;
  if (!rr.radius) rr.radius = recorded.radius;
  if (!rr.max_steps) rr.max_steps = recorded.max_steps;
  const Dataset ds = load.load(dataset, io);
  refuseOutputInside("--out", out_dir, ds.root);
  for (const char* name : {"field.csv", "field.json"})
    for (const auto& f : files)
      if (pathWithin(std::filesystem::path(out_dir) / name, f))
        throw std::invalid_argument("--out " + out_dir + ": the merged " + name + " would replace the shard " + f);
  const JobContext ctx(io.cancel, {});
  std::vector<FieldRow> rows;
  std::map<long long, std::string> pair_file;
  for (const auto& f : files) {
    ctx.throwIfCancelled();
    std::set<long long> pairs_here;
    for (FieldRow& r : parseFieldRowsCsv(readFile(f), f)) {
      pairs_here.insert(r.pair);
      rows.push_back(std::move(r));
    }
    for (long long p : pairs_here)
      if (auto [it, fresh] = pair_file.emplace(p, f); !fresh)
        throw std::invalid_argument(f + ": pair " + std::to_string(p) + " is also in " + it->second +
                                    " (the same shard given twice?)");
  }
  if (rows.empty()) throw std::invalid_argument("merge: the field shards hold no rows");
  std::stable_sort(rows.begin(), rows.end(), [](const FieldRow& a, const FieldRow& b) { return a.pair < b.pair; });
  // Every home must have all of its current cells, for every method it has.
  std::map<std::string, std::map<std::string, std::set<std::string>>> seen;  // home -> method -> currents
  for (const FieldRow& r : rows) seen[r.home][r.method].insert(r.current);
  for (const auto& [home, methods] : seen) {
    if (!ds.find(home)) throw std::invalid_argument("merge: home '" + home + "' is not a snapshot of " + dataset);
    const size_t expected = gridFieldCurrents(ds, home).size();
    for (const auto& [method, currents] : methods)
      if (currents.size() != expected)
        throw std::invalid_argument("merge: home " + home + ", method " + method + ": " +
                                    std::to_string(currents.size()) + " of " + std::to_string(expected) +
                                    " cells; a shard is missing");
  }
  const auto sums = summarizeField(rows, ds, rr);
  // Every output is made before the first is written: an interruption until then leaves nothing.
  struct Plot {
    std::string stem, svg, png;  // encoded: a big --home all merge holds thousands
  };
  std::vector<Plot> plot_files;
  if (plot)
    for (const auto& s : sums) {
      ctx.throwIfCancelled();
      plot_files.push_back({"field-" + safeName(s.home) + "-" + safeName(s.method),
                            fieldQuiverSvg(rows, ds, s.home, s.method, rr),
                            encodePng(fieldQuiverImage(rows, ds, s.home, s.method, 40, rr), "quiver plot")});
    }
  const std::string csv = fieldRowsCsv(rows);
  const std::string json = fieldJson(sums, ds, "{\"merged_shards\": " + std::to_string(files.size()) + "}");
  ctx.throwIfCancelled();
  std::filesystem::create_directories(out_dir);
  const std::filesystem::path dir(out_dir);
  writeFileAtomic(dir / "field.csv", csv);
  writeFileAtomic(dir / "field.json", json);
  for (const Plot& p : plot_files) {
    writeFileAtomic(dir / (p.stem + ".svg"), p.svg);
    writeFileAtomic(dir / (p.stem + ".png"), p.png);
  }
  const size_t plots = 2 * plot_files.size();
  if (print_json) {  // field.json, as `field --json` prints it
    io.out << json;
    return kExitOk;
  }
  io.out << fieldTable(sums) << "merged " << files.size() << " shards (" << rows.size() << " rows); wrote " << 2 + plots
         << " files to " << out_dir << "\n";
  return kExitOk;
}

}  // namespace

int runMerge(const std::vector<std::string>& args, Io io) {
  CLI::App app{
      "Join the shards of a run spread over machines with --shard K/N into the result one run would have given.\n"
      "Experiment shards: the NAME-shard-K-of-N.json files of `experiment NAME --shard K/N`.\n"
      "Field shards: the CSV files of `field --shard K/N` (needs --dataset for the grid and the return ratio)."};
  app.name(args.empty() ? "merge" : args[0]);
  std::vector<std::string> files;
  std::string out_dir, dataset;
  bool plot = false, print_json = false;
  LoadFlags load;
  ReturnRatioOptions rr;
  app.add_option("FILES", files, "shard files, all of one run")->required();
  app.add_option("--out,-o", out_dir, "output folder (created if needed)")->required();
  app.add_option("--dataset", dataset, "field shards: the dataset folder they were computed on");
  app.add_flag("--plot", plot, "field shards: also write quiver plots (SVG and PNG) per home and method");
  app.add_flag("--json", print_json,
               "print the merged summary JSON (as field --json or experiment --json) instead of the table");
  OptionFlags rr_flags;  // field shards: empty values are the shards' own
  rr_flags.mention_set = false;
  rr_flags.add(app, returnRatioOptionTable(), rr);
  addLoadOptions(app, load);
  if (auto rc = parseArgs(app, args, io)) return *rc;
  try {
    rr_flags.apply();
    const size_t json = static_cast<size_t>(
        std::count_if(files.begin(), files.end(), [](const std::string& f) { return endsWith(f, ".json"); }));
    const size_t csv = static_cast<size_t>(
        std::count_if(files.begin(), files.end(), [](const std::string& f) { return endsWith(f, ".csv"); }));
    if (json == files.size()) return mergeExperiments(files, out_dir, print_json, io);
    if (std::string e = rr.check(); !e.empty()) throw std::invalid_argument("--rr-*: " + e);
    if (csv == files.size()) return mergeFields(files, dataset, load, plot, print_json, rr, out_dir, io);
    throw std::invalid_argument("merge: give either experiment shards (.json) or field shards (.csv), all of one run");
  } catch (...) {
    return reportException(app.get_name(), io);
  }
}

}  // namespace hl::cli
