#include "playback_dialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QPushButton>
#include <QSpinBox>

#include "geometry/angles.h"
#include "homing/registry.h"
#include "sim/world.h"

namespace hl::gui {

namespace {

QDoubleSpinBox* spin(double lo, double hi, double value, const QString& suffix) {
  auto* s = new QDoubleSpinBox;
  s->setRange(lo, hi);
  s->setDecimals(2);
  s->setSingleStep(suffix == "°" ? 5.0 : 0.1);
  s->setValue(value);
  s->setSuffix(suffix);
  return s;
}

bool hasGrid(const Dataset* ds) {
  if (!ds || !ds->grid) return false;
  int cells = 0;
  for (const auto& s : ds->snapshots) cells += s.cell && s.ground_truth ? 1 : 0;
  return cells >= 2;
}

}  // namespace

PlaybackDialog::PlaybackDialog(std::shared_ptr<const Dataset> dataset, int home, PlaybackOptions options,
                               QWidget* parent)
    : QDialog(parent),
      dataset_(std::move(dataset)),
      options_(std::move(options)),
      environment_(new QComboBox),
      view_(new QComboBox),
      world_seed_(new QSpinBox),
      method_(new QComboBox),
      home_id_(new QComboBox),
      home_x_(spin(-1e4, 1e4, 0, " m")),
      home_y_(spin(-1e4, 1e4, 0, " m")),
      home_heading_(spin(-180, 180, 0, "°")),
      start_x_(spin(-1e4, 1e4, 2.0, " m")),
      start_y_(spin(-1e4, 1e4, 0.5, " m")),
      start_heading_(spin(-180, 180, 20, "°")),
      start_roll_(spin(-30, 30, 0, "°")),
      start_pitch_(spin(-30, 30, 0, "°")) {
  setWindowTitle(tr("Playback"));
  if (hasGrid(dataset_.get()))
    environment_->addItem(tr("Open dataset (%1)").arg(QString::fromStdString(dataset_->name)), QString());
  for (const auto& w : worldNames())
    environment_->addItem(tr("World: %1").arg(QString::fromStdString(w)), QString::fromStdString(w));
  view_->addItems({"strip", "pano", "rgbd"});
  world_seed_->setRange(1, 1000000);
  for (const auto& m : drivableMethodNames()) method_->addItem(QString::fromStdString(m));
  method_->setCurrentText(QString::fromStdString(options_.method));
  if (dataset_) {
    for (const auto& s : dataset_->snapshots)
      if (s.ground_truth) home_id_->addItem(QString::fromStdString(s.id));
    if (home >= 0 && home < static_cast<int>(dataset_->snapshots.size()))
      home_id_->setCurrentText(QString::fromStdString(dataset_->snapshots[static_cast<size_t>(home)].id));
  }

  auto* form = new QFormLayout;
  form->addRow(tr("Environment"), environment_);
  form->addRow(tr("World view"), view_);
  form->addRow(tr("World seed"), world_seed_);
  form->addRow(tr("Method"), method_);
  form->addRow(tr("Home snapshot"), home_id_);
  form->addRow(tr("Home x"), home_x_);
  form->addRow(tr("Home y"), home_y_);
  form->addRow(tr("Home heading"), home_heading_);
  form->addRow(tr("Start x"), start_x_);
  form->addRow(tr("Start y"), start_y_);
  form->addRow(tr("Start heading"), start_heading_);
  form->addRow(tr("Start roll"), start_roll_);
  form->addRow(tr("Start pitch"), start_pitch_);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
  buttons->button(QDialogButtonBox::Ok)->setText(tr("Run"));
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  form->addRow(buttons);
  setLayout(form);
  connect(environment_, &QComboBox::currentIndexChanged, this, &PlaybackDialog::environmentChanged);
  environmentChanged();
}

void PlaybackDialog::environmentChanged() {
  const bool world = !environment_->currentData().toString().isEmpty();
  for (QWidget* w : std::initializer_list<QWidget*>{view_, world_seed_, home_x_, home_y_, home_heading_, start_heading_,
                                                    start_roll_, start_pitch_})
    w->setEnabled(world);
  home_id_->setEnabled(!world);
  if (!world && dataset_) {
    // Start in a corner of the grid, away from the home.
    const auto& s = dataset_->snapshots;
    for (auto it = s.rbegin(); it != s.rend(); ++it)
      if (it->cell && it->ground_truth) {
        start_x_->setValue(it->ground_truth->x);
        start_y_->setValue(it->ground_truth->y);
        break;
      }
  }
}

PlaybackRequest PlaybackDialog::request() const {
  PlaybackRequest r;
  r.options = options_;
  r.options.method = method_->currentText().toStdString();
  r.world = environment_->currentData().toString().toStdString();
  r.world_seed = static_cast<unsigned long long>(world_seed_->value());
  r.view = view_->currentText().toStdString();
  r.home.x = home_x_->value();
  r.home.y = home_y_->value();
  r.home.heading = deg2rad(home_heading_->value());
  r.start.x = start_x_->value();
  r.start.y = start_y_->value();
  r.start.heading = deg2rad(start_heading_->value());
  r.start.tilt.roll = deg2rad(start_roll_->value());
  r.start.tilt.pitch = deg2rad(start_pitch_->value());
  r.home_id = home_id_->currentText().toStdString();
  if (r.world.empty() && dataset_) {
    // On a grid the robot keeps the database heading; the start is only a position.
    r.start.heading = 0;
    r.start.tilt = {};
  }
  return r;
}

}  // namespace hl::gui
