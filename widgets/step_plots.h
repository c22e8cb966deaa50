#pragma once
// Small linked plots over a playback run's steps: one panel per series (distance to home,
// direction error, matches used, step time...) side by side on a shared step axis, a cursor
// line at the shown step with its value, and an explicit empty state. A click or a drag in
// any panel moves the cursor (stepClicked); setCursor only draws it.
//
//   auto* plots = new hl::StepPlots;
//   plots->setSeries({{"distance to home", "m", s.distance_m}, {"matches", "", s.matches}});
//   connect(plots, &hl::StepPlots::stepClicked, controls, &hl::PlaybackControls::setStep);
//
// NaN values are gaps (a failed vector has no direction error). Steps are 0-based.

#include <vector>

#include <QRectF>
#include <QString>
#include <QWidget>

namespace hl {

struct StepSeriesPlot {
  QString title;
  QString unit;                // appended to values ("m", "deg", "ms"); empty for counts
  std::vector<double> values;  // one per step; NaN = no value
};

class StepPlots : public QWidget {
  Q_OBJECT

 public:
  explicit StepPlots(QWidget* parent = nullptr);

  void setSeries(std::vector<StepSeriesPlot> series);  // every series one value per step
  void clear();                                        // the empty state
  void setEmptyText(const QString& text);
  int stepCount() const;
  const std::vector<StepSeriesPlot>& series() const { return series_; }

  void setCursor(int step);  // clamped; -1 hides it
  int cursor() const { return cursor_; }
  // Where panel i's data is drawn, and the step under a widget x position (-1 outside).
  QRectF plotRect(int i) const;
  int stepAt(const QPointF& pos) const;
  // The text drawn at the cursor of panel i ("0.42 m", "no value").
  QString cursorText(int i) const;

  QSize sizeHint() const override { return {720, 130}; }
  QSize minimumSizeHint() const override { return {240, 90}; }

 signals:
  void stepClicked(int step);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;

 private:
  std::vector<StepSeriesPlot> series_;
  QString empty_text_;
  int cursor_ = -1;
};

}  // namespace hl
