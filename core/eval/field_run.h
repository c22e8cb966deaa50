#pragma once
// A whole vector-field run over a grid database, everything around computeGridField: a
// journal of finished pairs (a killed run resumes), shards, the summaries, and the outputs
// (CSV, JSON next to it, quiver plots) written atomically. `hominglab-cli field` is flags
// around this; the GUI runs it without outputs, with a journal in its cache folder.
//
//   hl::FieldRequest r;  r.homes = {"g_4_8"};  r.options.methods = {"alv"};  r.out = "field.csv";
//   hl::FieldRun run(ds, r);                 // checks everything, opens the journal
//   if (run.resumed() > 0) say("resuming");
//   hl::FieldResult res = run.run(&cache, ctx);   // Cancelled: nothing written, journal kept
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "dataset/dataset.h"
#include "eval/field_report.h"
#include "eval/grid_field.h"
#include "features/feature_cache.h"
#include "jobs/progress.h"
#include "util/journal.h"

namespace hl {

struct FieldRequest {
  std::vector<std::string> homes;     // snapshot ids with ground truth
  GridFieldOptions options;           // methods, homing and feature options, threads, shard
  ReturnRatioOptions return_ratio;    // defaults from the grid
  std::string preset;                 // recorded in the JSON ("" = none)
  std::filesystem::path out;          // the rows' CSV ("" = write nothing); the JSON next to it
  std::filesystem::path plot;         // "": no plots; else FILE.svg (+ .png), per home and method
                                      // STEM-HOME-METHOD.svg when there is more than one
  std::filesystem::path journal;      // "": OUT.journal when out is set, else journal_dir's, else none
  std::filesystem::path journal_dir;  // a folder: the journal is FINGERPRINT.journal there (the GUI's)
  bool restart = false;               // discard an earlier journal instead of resuming it
};

struct FieldResult {
  std::vector<FieldRow> rows;
  std::vector<FieldSummary> summaries;  // empty for a shard (summaries need all rows)
  std::string json;                     // the summary JSON (written next to the CSV when out is set)
  std::filesystem::path json_path;      // "" without out
  int plots = 0;                        // SVG and PNG files written
  long long extracted = 0;              // views whose features were not in the cache
};

// OUT.json next to OUT.csv.
std::filesystem::path fieldJsonPath(const std::filesystem::path& out);

class FieldRun {
 public:
  // Checks the request (options, paths: out must not end in .json, plot must end in .svg, a
  // shard cannot plot) and opens the journal. Throws std::invalid_argument naming the option,
  // std::runtime_error for a journal of other options.
  FieldRun(const Dataset& ds, FieldRequest request);
  ~FieldRun();
  size_t resumed() const;                     // pairs found in the journal
  std::filesystem::path journalPath() const;  // "" without a journal
  FieldResult run(FeatureCache* cache, const JobContext& ctx);

 private:
  const Dataset& ds_;
  FieldRequest r_;
  std::unique_ptr<Journal> journal_;
};

}  // namespace hl
