#pragma once
// The workbench's background work, one job per slot ("match", "methods", "field",
// "playback"...). Starting a job in a slot cancels the one running there, whose result is
// then dropped: a newer request always supersedes an older one. Work runs on Qt's thread
// pool with a hl::JobContext (cancel flag and progress); its result, or its error, comes
// back on the runner's (GUI) thread. Nothing here touches a widget. Jobs run on the runner's
// own thread pool, never on Qt's global one: Qt's raster engine scales images on the global
// pool while painting, so a long job there would freeze the GUI thread mid-paint.
//
//   runner.start<Rows>("field", tr("Vector field"),
//       [=](const hl::JobContext& ctx) { return computeGridField(..., ctx); },
//       [this](Rows rows) { map->setField(std::move(rows), ...); },
//       [this](const QString& error) { report(error); });
//   runner.cancelAll();   // the status bar's Cancel button

#include <exception>
#include <functional>
#include <map>
#include <memory>
#include <utility>

#include <QFutureWatcher>
#include <QObject>
#include <QPointer>
#include <QString>
#include <QThreadPool>
#include <QtConcurrent/QtConcurrentRun>

#include "jobs/progress.h"

namespace hl::gui {

class JobRunner : public QObject {
  Q_OBJECT

 public:
  explicit JobRunner(QObject* parent = nullptr);
  // Cancels every job and waits for them to stop (each checks its flag between steps).
  ~JobRunner() override;

  template <typename Result>
  void start(const QString& slot, const QString& title, std::function<Result(const JobContext&)> work,
             std::function<void(Result)> done, std::function<void(const QString&)> failed = {});

  void cancel(const QString& slot);
  void cancelAll();
  bool running(const QString& slot) const { return slots_.count(slot) != 0; }
  bool busy() const { return !slots_.empty(); }
  int runningCount() const { return static_cast<int>(slots_.size()); }
  // Jobs whose work has not yet come back, superseded and cancelled ones included: once it is
  // 0, no result of an earlier start can still arrive (what a test of "dropped" waits for).
  int inFlight() const { return in_flight_; }

 signals:
  // Of the job that reported last; fraction in [0, 1], or < 0 when unknown.
  void progress(const QString& title, double fraction, const QString& what);
  void busyChanged(bool busy);
  void finished(const QString& slot);
  // The last job in flight has come back (its result delivered or dropped).
  void drained();

 private:
  struct Running {
    int generation = 0;
    std::shared_ptr<CancelFlag> cancel;
  };
  // Registers a new job in `slot` (cancelling the old one) and returns its generation.
  int enter(const QString& slot, std::shared_ptr<CancelFlag> cancel);
  // True if `generation` is still the slot's current job; removes it either way when so.
  bool leave(const QString& slot, int generation);
  // Reports of a job no longer current in its slot are dropped.
  ProgressFn progressTo(const QString& slot, int generation, const QString& title);

  std::map<QString, Running> slots_;
  int next_generation_ = 0;
  int in_flight_ = 0;
  QThreadPool pool_;
};

namespace detail {
template <typename Result>
struct JobOutcome {
  std::shared_ptr<Result> value;  // null on failure or cancellation
  QString error;                  // empty when cancelled
};
}  // namespace detail

template <typename Result>
void JobRunner::start(const QString& slot, const QString& title, std::function<Result(const JobContext&)> work,
                      std::function<void(Result)> done, std::function<void(const QString&)> failed) {
  auto cancel = std::make_shared<CancelFlag>(false);
  const int generation = enter(slot, cancel);
  emit progress(title, -1.0, QString());
  using Outcome = detail::JobOutcome<Result>;
  auto* watcher = new QFutureWatcher<Outcome>(this);
  ++in_flight_;
  connect(watcher, &QFutureWatcherBase::finished, this,
          [this, watcher, slot, generation, done = std::move(done), failed = std::move(failed)] {
            Outcome outcome = watcher->result();
            watcher->deleteLater();
            if (leave(slot, generation)) {  // else superseded or cancelled: dropped
              if (outcome.value) {
                done(std::move(*outcome.value));
              } else if (!outcome.error.isEmpty() && failed) {
                failed(outcome.error);
              }
            }
            if (--in_flight_ == 0) emit drained();
          });
  const ProgressFn report = progressTo(slot, generation, title);
  watcher->setFuture(QtConcurrent::run(&pool_, [work = std::move(work), cancel, report]() -> Outcome {
    if (cancel->load()) return {};  // superseded while it waited for a thread
    try {
      const JobContext ctx(cancel.get(), report);
      return {std::make_shared<Result>(work(ctx)), {}};
    } catch (const Cancelled&) {
      return {};
    } catch (const std::exception& e) {
      return {nullptr, QString::fromStdString(e.what())};
    } catch (...) {
      return {nullptr, QStringLiteral("unknown error")};
    }
  }));
}

}  // namespace hl::gui
