#include "widgets/playback_panel.h"

#include <cmath>

#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QVBoxLayout>

#include "playback/run_summary.h"
#include "widgets/display_format.h"
#include "widgets/playback_controls.h"
#include "widgets/step_plots.h"

namespace hl {

namespace {

const char* const kKeys[] = {"outcome", "stop_reason", "final_error", "steps", "path", "collisions", "time"};

QString rowTitle(const QString& key) {
  if (key == "outcome") return QObject::tr("Outcome");
  if (key == "stop_reason") return QObject::tr("Stop reason");
  if (key == "final_error") return QObject::tr("Final error");
  if (key == "steps") return QObject::tr("Steps");
  if (key == "path") return QObject::tr("Path");
  if (key == "collisions") return QObject::tr("Collisions");
  return QObject::tr("Time");
}

}  // namespace

PlaybackPanel::PlaybackPanel(QWidget* parent) : QWidget(parent) {
  setObjectName("playbackPanel");
  controls_ = new PlaybackControls(this);
  plots_ = new StepPlots(this);
  plots_->setEmptyText(
      tr("No playback run. Run > Playback… (Ctrl+P) runs one; File > Open Playback Run… opens a saved one."));
  summary_ = new QWidget(this);
  auto* form = new QFormLayout(summary_);
  form->setContentsMargins(4, 0, 4, 0);
  form->setVerticalSpacing(1);
  form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
  for (const char* key : kKeys) {
    auto* v = new QLabel(summary_);
    v->setObjectName(QString("summary_") + key);
    v->setTextInteractionFlags(Qt::TextSelectableByMouse);
    v->setWordWrap(QLatin1String(key) == "stop_reason");  // the one long value
    form->addRow(rowTitle(key) + ":", v);
  }
  summary_->setMinimumWidth(320);
  summary_->setMaximumWidth(420);

  auto* below = new QHBoxLayout;
  below->addWidget(summary_);
  below->addWidget(plots_, 1);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(controls_);
  layout->addLayout(below, 1);

  connect(controls_, &PlaybackControls::stepChanged, this, [this](int step) {
    plots_->setCursor(step);
    emit stepChanged(step);
  });
  connect(plots_, &StepPlots::stepClicked, controls_, &PlaybackControls::setStep);
  clear();
}

QStringList PlaybackPanel::summaryKeys() {
  QStringList keys;
  for (const char* k : kKeys) keys << k;
  return keys;
}

QLabel* PlaybackPanel::value(const QString& key) const { return summary_->findChild<QLabel*>("summary_" + key); }

QString PlaybackPanel::summaryText(const QString& key) const {
  const QLabel* v = value(key);
  return v ? v->text() : QString();
}

void PlaybackPanel::setRun(std::shared_ptr<const PlaybackRun> run, const QString& title) {
  run_ = std::move(run);
  {
    const QSignalBlocker block(controls_);  // a new run starts at step 0 without recomputing the old one's
    controls_->setStepCount(run_ ? static_cast<int>(run_->steps.size()) : 0);
    controls_->setStep(0);
  }
  summary_->setVisible(run_ != nullptr);
  if (!run_) {
    controls_->setLabel(tr("No playback run"));
    plots_->clear();
    return;
  }
  const PlaybackRun& r = *run_;
  controls_->setLabel(title.isEmpty() ? QString::fromStdString(r.method) : title);
  value("outcome")->setText(r.reached ? tr("reached home (within %1)").arg(formatMetres(r.reach_radius))
                                      : tr("not home (outside %1)").arg(formatMetres(r.reach_radius)));
  const QString meaning = QString::fromStdString(stopReasonMeaning(r.stop_reason));
  value("stop_reason")->setText(QString::fromStdString(r.stop_reason) + (meaning.isEmpty() ? "" : ": " + meaning));
  const double start_error = std::hypot(r.start.x - r.home.x, r.start.y - r.home.y);
  const QString from = tr(" (from %1)").arg(formatMetres(start_error));
  value("final_error")->setText(formatMetres(r.final_error) + from);
  value("steps")->setText(QString::number(r.steps.size()));
  value("path")->setText(formatMetres(r.path_length));
  value("collisions")->setText(QString::number(r.collisions));
  value("time")->setText(
      tr("%1 (initial matching %2)").arg(formatSeconds(runSeconds(r), 2), formatSeconds(r.initial_seconds, 2)));
  const StepSeries s = stepSeries(r);
  plots_->setSeries({{tr("distance to home"), "m", s.distance_m},
                     {tr("direction error"), "deg", s.direction_error_deg},
                     {tr("matches used"), "", s.used},
                     {tr("step time"), "ms", s.step_ms}});
  plots_->setCursor(0);
}

void PlaybackPanel::showStep(int step) {
  {
    const QSignalBlocker block(controls_);
    controls_->setStep(step);
  }
  plots_->setCursor(controls_->step());
}

}  // namespace hl
