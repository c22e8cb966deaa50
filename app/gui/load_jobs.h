#pragma once
// The GUI's snapshot decoding in the background (datasets open through a JobRunner, which
// cancels). The job is a plain function that never throws (failures come back as a message
// naming the file) and touches no widget, so it can run on any thread.
//
//   hl::gui::runInBackground(this, &pool, [ds, i] { return hl::gui::loadViewsJob(ds, i); },
//                            [this](hl::gui::ViewsJobResult r) { ... });   // on the GUI thread

#include <memory>
#include <type_traits>
#include <utility>
#include <vector>

#include <QFutureWatcher>
#include <QObject>
#include <QString>
#include <QThreadPool>
#include <QtConcurrent/QtConcurrentRun>

#include "dataset/dataset.h"
#include "dataset/view.h"

namespace hl::gui {

struct ViewsJobResult {
  std::shared_ptr<const Dataset> dataset;    // the dataset the snapshot belongs to
  int snapshot = -1;                         // index into dataset->snapshots
  std::shared_ptr<std::vector<View>> views;  // null on failure
  QString error;
};

ViewsJobResult loadViewsJob(std::shared_ptr<const Dataset> dataset, int snapshot);

// Runs `work` on `pool` and then `done(result)` on `context`'s thread. If `context` is
// destroyed first, `done` is never called (the work still finishes, harmlessly). Not Qt's
// global pool: the raster paint engine uses it while painting (see job_runner.h).
template <typename Work, typename Done>
void runInBackground(QObject* context, QThreadPool* pool, Work work, Done done) {
  using Result = std::invoke_result_t<Work>;
  auto* watcher = new QFutureWatcher<Result>(context);
  QObject::connect(watcher, &QFutureWatcherBase::finished, context, [watcher, done = std::move(done)]() mutable {
    done(watcher->result());
    watcher->deleteLater();
  });
  watcher->setFuture(QtConcurrent::run(pool, std::move(work)));
}

}  // namespace hl::gui
