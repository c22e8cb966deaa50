#pragma once
// The workbench's state and work, without widgets: the open dataset, the chosen home and
// current snapshots, their matches and every method's vector, a vector field, a playback run
// and its cursor. Each change starts the background job it needs (JobRunner: a newer request
// supersedes the older one) and the results arrive as typed signals on the GUI thread, which
// the main window routes to its panels.
//
//   Workbench wb([&] { return options_panel->options(); }, cache_path);
//   connect(&wb, &Workbench::resultsReady, table, &ResultsTable::setResults);
//   wb.setDataset(ds);  wb.setHome(0);  wb.setCurrent(4);   // matches, then vectors

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <QObject>
#include <QString>

#include "job_runner.h"
#include "workbench_jobs.h"

namespace hl::gui {

class Workbench : public QObject {
  Q_OBJECT

 public:
  using OptionsSource = std::function<PlaybackOptions()>;

  // `cache_path`: the feature cache file ("" = none, every extraction is recomputed).
  Workbench(OptionsSource options, const QString& cache_path, QObject* parent = nullptr);
  ~Workbench() override;

  JobRunner& jobs() { return jobs_; }
  FeatureCache* cache() const { return cache_.get(); }

  void setDataset(std::shared_ptr<const Dataset> dataset);  // cancels all work, clears everything
  const std::shared_ptr<const Dataset>& dataset() const { return dataset_; }
  void setHome(int snapshot);
  void setCurrent(int snapshot);
  int home() const { return home_; }
  int current() const { return current_; }
  // The methods the results table shows; empty = every registered method.
  void setMethods(std::vector<std::string> methods);
  std::vector<std::string> methods() const;

  void recomputeMatches();                       // extractor or matcher changed
  void recomputeVectors();                       // a method's options changed (same matches)
  void computeField(const std::string& method);  // the home's field over the grid
  void runPlayback(const PlaybackRequest& request);
  // A run saved by `hominglab-cli playback` or the GUI (trajectory.csv + run.json). Its world
  // (or the open dataset, if it is the run's) is rebuilt so the steps' views can be shown.
  void openRun(const QString& dir);
  void saveRun(const QString& dir);
  void setCursor(int step);  // shows that step's view, matches and vectors
  int cursor() const { return cursor_; }

  const PairJob* pair() const { return pair_ ? &*pair_ : nullptr; }
  const std::vector<MethodResult>& results() const { return results_; }
  const std::vector<FieldRow>& field() const { return field_; }
  const PlaybackJob* playback() const { return playback_ ? &*playback_ : nullptr; }

 signals:
  void pairStarted(const QString& what);
  void pairReady(const hl::gui::PairJob& pair);
  void pairFailed(const QString& message);
  void resultsReady(const std::vector<hl::MethodResult>& results);
  void fieldStarted(const QString& method);
  void fieldReady(const std::vector<hl::FieldRow>& rows, const QString& title);
  void playbackReady(const hl::gui::PlaybackJob& run);
  // The home's image difference map (grid databases with a panorama view), or why there is none.
  void idfMapReady(const hl::IdfMap& map);
  void idfMapUnavailable(const QString& why);
  void cursorChanged(int step);
  void errorOccurred(const QString& title, const QString& message);
  void statusMessage(const QString& text);

 private:
  void startPairJob();
  void startIdfMapJob();
  void pairDone(PairJob job);

  OptionsSource options_;
  std::shared_ptr<FeatureCache> cache_;  // shared with running jobs: a cancelled one may outlive us
  JobRunner jobs_;
  std::shared_ptr<const Dataset> dataset_;
  int home_ = -1, current_ = -1, cursor_ = -1;
  std::vector<std::string> methods_;
  std::optional<PairJob> pair_;
  std::vector<MethodResult> results_;
  std::vector<FieldRow> field_;
  std::optional<PlaybackJob> playback_;
  std::string idf_key_;  // what the image difference map shown (or computing) was made from
};

}  // namespace hl::gui
