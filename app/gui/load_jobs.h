#pragma once
// The GUI's background work: opening a dataset and decoding one snapshot's images. Each job
// is a plain function that never throws (failures come back as a message naming the file,
// line and field) and touches no widget, so it can run on any thread.
//
//   hl::gui::runInBackground(this, &pool, [p] { return hl::gui::loadDatasetJob(p); },
//                            [this](hl::gui::DatasetJobResult r) { ... });   // on the GUI thread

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
#include "dataset/import_options.h"
#include "dataset/view.h"

namespace hl::gui {

struct DatasetJobResult {
  QString path;
  std::shared_ptr<const Dataset> dataset;  // null on failure
  QString error;
};

struct ViewsJobResult {
  std::shared_ptr<const Dataset> dataset;    // the dataset the snapshot belongs to
  int snapshot = -1;                         // index into dataset->snapshots
  std::shared_ptr<std::vector<View>> views;  // null on failure
  QString error;
};

DatasetJobResult loadDatasetJob(const QString& path, const LoadOptions& options = {});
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
