#include "job_runner.h"

#include <algorithm>

#include <QMetaObject>
#include <QThread>

namespace hl::gui {

JobRunner::JobRunner(QObject* parent) : QObject(parent) {
  // Superseded jobs finish in the background while their successors start: room for both.
  pool_.setMaxThreadCount(std::max(4, QThread::idealThreadCount()));
}

JobRunner::~JobRunner() {
  cancelAll();
  pool_.waitForDone();
}

int JobRunner::enter(const QString& slot, std::shared_ptr<CancelFlag> cancel) {
  const bool was_busy = busy();
  if (auto it = slots_.find(slot); it != slots_.end()) it->second.cancel->store(true);
  const int generation = ++next_generation_;
  slots_[slot] = Running{generation, std::move(cancel)};
  if (!was_busy) emit busyChanged(true);
  return generation;
}

bool JobRunner::leave(const QString& slot, int generation) {
  auto it = slots_.find(slot);
  if (it == slots_.end() || it->second.generation != generation) return false;
  slots_.erase(it);
  emit finished(slot);
  if (!busy()) emit busyChanged(false);
  return true;
}

void JobRunner::cancel(const QString& slot) {
  auto it = slots_.find(slot);
  if (it == slots_.end()) return;
  it->second.cancel->store(true);
  slots_.erase(it);
  emit finished(slot);
  if (!busy()) emit busyChanged(false);
}

void JobRunner::cancelAll() {
  if (slots_.empty()) return;
  for (auto& [slot, job] : slots_) job.cancel->store(true);
  const auto cancelled = std::move(slots_);
  slots_.clear();
  for (const auto& [slot, job] : cancelled) emit finished(slot);
  emit busyChanged(false);
}

ProgressFn JobRunner::progressTo(const QString& slot, int generation, const QString& title) {
  // Called on worker threads: hop to the runner's thread. QPointer drops reports that arrive
  // after the runner is gone.
  QPointer<JobRunner> self(this);
  return [self, slot, generation, title](double fraction, std::string_view what) {
    const QString text = QString::fromUtf8(what.data(), static_cast<qsizetype>(what.size()));
    QMetaObject::invokeMethod(
        self.data(),
        [self, slot, generation, title, fraction, text] {
          if (!self) return;
          const auto it = self->slots_.find(slot);
          if (it != self->slots_.end() && it->second.generation == generation)
            emit self->progress(title, fraction, text);
        },
        Qt::QueuedConnection);
  };
}

}  // namespace hl::gui
