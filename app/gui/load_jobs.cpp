#include "load_jobs.h"

#include <exception>
#include <stdexcept>
#include <string>

#include "dataset/load.h"

namespace hl::gui {

namespace {

// The message of whatever was thrown; DatasetError's already names file, line and field.
QString currentExceptionMessage() {
  try {
    throw;
  } catch (const std::exception& e) {
    return QString::fromStdString(e.what());
  } catch (...) {
    return QStringLiteral("unknown error");
  }
}

}  // namespace

ViewsJobResult loadViewsJob(std::shared_ptr<const Dataset> dataset, int snapshot) {
  ViewsJobResult r;
  r.dataset = std::move(dataset);
  r.snapshot = snapshot;
  try {
    if (!r.dataset || snapshot < 0 || snapshot >= static_cast<int>(r.dataset->snapshots.size()))
      throw std::out_of_range("no snapshot " + std::to_string(snapshot));
    r.views =
        std::make_shared<std::vector<View>>(loadViews(*r.dataset, r.dataset->snapshots[static_cast<size_t>(snapshot)]));
  } catch (...) {
    r.error = currentExceptionMessage();
  }
  return r;
}

}  // namespace hl::gui
