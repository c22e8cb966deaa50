#pragma once
// The image-difference panel (docs/evaluation.md): on the left the rotational IDF of the
// current pair (difference against the turn of the home panorama, its minimum and
// rotational catchment marked), on the right, for a grid database, the IDF of every cell to
// the home as a heat map with home and the current cell marked. Each side has its own empty
// state saying why there is nothing (no panorama, no grid, still computing).
//
//   panel->setRidf(hl::ridfCurve(home, current, hl::IdfMetric::Rms));   // core/holistic
//   panel->setIdfMap(map);                          // from idfMap (core/eval/idf_map.h)
//   panel->setCurrentCell(GridCell{3, 8});

#include <optional>
#include <vector>

#include <QString>
#include <QWidget>

#include "eval/idf_map.h"
#include "holistic/image_difference.h"

namespace hl {

class ImageDifferencePanel : public QWidget {
  Q_OBJECT

 public:
  explicit ImageDifferencePanel(QWidget* parent = nullptr);

  void setRidf(RidfCurve curve);
  void clearRidf(const QString& why);
  void setIdfMap(IdfMap map);
  void clearIdfMap(const QString& why);
  void setCurrentCell(std::optional<GridCell> cell);

  const std::optional<RidfCurve>& ridf() const { return ridf_; }
  const std::optional<IdfMap>& idfMap() const { return map_; }
  // What each side says: its caption, or why it is empty.
  QString ridfText() const;
  QString mapText() const;

  QSize sizeHint() const override { return {720, 260}; }
  QSize minimumSizeHint() const override { return {320, 160}; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  void paintRidf(class QPainter& p, const QRectF& r) const;
  void paintMap(class QPainter& p, const QRectF& r) const;

  std::optional<RidfCurve> ridf_;
  std::optional<IdfMap> map_;
  std::optional<GridCell> current_;
  QString ridf_empty_, map_empty_;
};

}  // namespace hl
