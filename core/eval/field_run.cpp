#include "eval/field_run.h"

#include <algorithm>
#include <cctype>
#include <stdexcept>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "dataset/image_io.h"
#include "util/atomic_file.h"
#include "util/output_path.h"

namespace hl {

namespace fs = std::filesystem;

namespace {

std::string safeName(std::string s) {
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_') c = '_';
  return s;
}

fs::path withExtension(fs::path path, const std::string& ext) {
  path.replace_extension(ext);
  return path;
}

fs::path plotPath(const fs::path& plot, bool single, const std::string& home, const std::string& method) {
  if (single) return plot;
  fs::path p = plot;
  p.replace_filename(plot.stem().string() + "-" + safeName(home) + "-" + safeName(method) + plot.extension().string());
  return p;
}

// The options as the JSON records them: the fingerprint leaves the shard out, so that all
// shards of one run carry the same one (merge checks it).
std::string optionsJson(const Dataset& ds, const FieldRequest& r, size_t rows) {
  GridFieldOptions whole = r.options;
  whole.shard = 0;
  whole.shards = 1;
  const GridLayout& g = *ds.grid;
  const double spacing = std::min(g.spacing.x(), g.spacing.y());
  const ReturnRatioOptions& rr = r.return_ratio;
  nlohmann::json options{{"homes", r.homes},
                         {"methods", r.options.methods},
                         {"preset", r.preset},
                         {"view", ds.views[static_cast<size_t>(viewIndex(ds, r.options.features.view))].name},
                         {"extractor", r.options.features.extractor.key()},
                         {"matcher", r.options.features.match.key()},
                         {"return_ratio",
                          {{"step_m", rr.step.value_or(spacing)},
                           {"radius_m", rr.radius.value_or(1.5 * spacing)},
                           {"max_steps", rr.max_steps.value_or(2 * (g.nx + g.ny))}}},
                         {"rows", rows},
                         {"fingerprint", fnv1aHex(gridFieldFingerprint(ds, r.homes, whole))}};
  if (r.options.shards > 1) {
    options["shard"] = std::to_string(r.options.shard + 1) + "/" + std::to_string(r.options.shards);
    options["note"] = "summaries need all rows: join the shards with hominglab-cli merge";
  }
  return options.dump();
}

}  // namespace

fs::path fieldJsonPath(const fs::path& out) { return withExtension(out, ".json"); }

FieldRun::FieldRun(const Dataset& ds, FieldRequest request) : ds_(ds), r_(std::move(request)) {
  if (std::string e = r_.options.check(); !e.empty()) throw std::invalid_argument(e);
  if (std::string e = r_.return_ratio.check(); !e.empty()) throw std::invalid_argument("return ratio: " + e);
  if (r_.options.shards > 1 && !r_.plot.empty())
    throw std::invalid_argument("--plot: a shard has only part of the rows; plot with `hominglab-cli merge --plot`");
  if (!r_.out.empty() && (r_.out.filename().empty() || r_.out == fieldJsonPath(r_.out)))
    throw std::invalid_argument("--out: '" + r_.out.string() +
                                "' must name a file not ending in .json (e.g. field.csv)");
  if (!r_.plot.empty() && r_.plot.extension() != ".svg")
    throw std::invalid_argument("--plot: '" + r_.plot.string() + "' must end in .svg (the PNG goes next to it)");
  // Before any work: every file this run writes is an ordinary file (or a link to one) outside
  // the dataset. The per-home plot names share --plot's folder.
  std::vector<std::pair<std::string, fs::path>> outputs;
  if (!r_.out.empty())
    outputs = {
        {"--out", r_.out}, {"--out's JSON", fieldJsonPath(r_.out)}, {"--out's journal", r_.out.string() + ".journal"}};
  if (!r_.plot.empty()) {
    outputs.emplace_back("--plot", r_.plot);
    outputs.emplace_back("--plot's PNG", withExtension(r_.plot, ".png"));
  }
  for (const auto& [option, path] : outputs) {
    resolveOutput(option, path);
    refuseOutputInside(option, path, ds_.root);
  }
  const std::string fingerprint = gridFieldFingerprint(ds_, r_.homes, r_.options);
  if (r_.journal.empty() && !r_.out.empty()) r_.journal = r_.out.string() + ".journal";
  if (r_.journal.empty() && !r_.journal_dir.empty()) r_.journal = r_.journal_dir / (fnv1aHex(fingerprint) + ".journal");
  if (r_.journal.empty()) return;
  if (r_.restart) fs::remove(r_.journal);
  journal_ = std::make_unique<Journal>(r_.journal, fingerprint);
}

FieldRun::~FieldRun() = default;

size_t FieldRun::resumed() const { return journal_ ? journal_->resumed() : 0; }

fs::path FieldRun::journalPath() const { return journal_ ? journal_->path() : fs::path(); }

FieldResult FieldRun::run(FeatureCache* cache, const JobContext& ctx) {
  FieldResult res;
  const auto misses0 = cache ? cache->stats().misses : 0;
  res.rows = computeGridField(ds_, r_.homes, r_.options, cache, journal_.get(), ctx);
  res.extracted = cache ? static_cast<long long>(cache->stats().misses - misses0) : 0;
  if (r_.options.shards == 1) res.summaries = summarizeField(res.rows, ds_, r_.return_ratio);
  res.json = fieldJson(res.summaries, ds_, optionsJson(ds_, r_, res.rows.size()));
  if (!r_.out.empty()) {
    res.json_path = fieldJsonPath(r_.out);
    if (r_.out.has_parent_path()) fs::create_directories(r_.out.parent_path());
    writeFileAtomic(r_.out, fieldRowsCsv(res.rows));
    writeFileAtomic(res.json_path, res.json);
  }
  if (!r_.plot.empty()) {
    if (r_.plot.has_parent_path()) fs::create_directories(r_.plot.parent_path());
    const bool single = res.summaries.size() == 1;
    for (const FieldSummary& s : res.summaries) {
      const fs::path svg = plotPath(r_.plot, single, s.home, s.method);
      writeFileAtomic(svg, fieldQuiverSvg(res.rows, ds_, s.home, s.method, r_.return_ratio));
      writePng(withExtension(svg, ".png"), fieldQuiverImage(res.rows, ds_, s.home, s.method, 40, r_.return_ratio));
      res.plots += 2;
    }
  }
  if (journal_) journal_->remove();
  return res;
}

}  // namespace hl
