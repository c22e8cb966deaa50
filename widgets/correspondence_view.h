#pragma once
// The matches between two views (Fang & Lyons 2018 Fig. 2): the home view's image above, the current
// view's below, one line per kept correspondence, coloured by what the chosen homing method
// did with it. A row of checkable legend buttons (colour, name, count) switches categories;
// wheel zooms around the mouse, drag pans, double-click fits; hovering a feature describes
// it under the view, clicking selects its match.
//
//   auto* v = new hl::CorrespondenceView;
//   v->setPair(std::make_shared<const hl::PairMatches>(hl::matchSnapshots(ds, home, cur, o, &cache)));
//   v->setFlags(rows[0].vector.flags, "hsv");
//   connect(v, &hl::CorrespondenceView::matchSelected, this, [](int k) { ... });
//
// Drawing is one item per category that paints all its lines in one drawLines call with a
// cosmetic pen (thousands of lines stay smooth; one big QPainterPath would not), and hit
// testing is by nearest feature, so no item per match exists.

#include <array>
#include <memory>
#include <optional>
#include <vector>

#include <QImage>
#include <QPointF>
#include <QRectF>
#include <QString>
#include <QWidget>

#include "homing/homing_vector.h"
#include "pipeline/pair_matching.h"
#include "widgets/match_category.h"

class QGraphicsPathItem;
class QGraphicsPixmapItem;
class QGraphicsScene;
class QGraphicsSimpleTextItem;
class QGraphicsView;
class QLabel;
class QPainter;
class QToolButton;

namespace hl {

class MatchLinesItem;  // correspondence_view.cpp

class CorrespondenceView : public QWidget {
  Q_OBJECT

 public:
  explicit CorrespondenceView(QWidget* parent = nullptr);

  // Home view's image above, current view's below, one line per entry of
  // pair->correspondences joining home.pixel and current.pixel. Null clears (shows the
  // placeholder message). Clears the flags (they belong to the previous pair) and the selection.
  void setPair(std::shared_ptr<const PairMatches> pair);
  std::shared_ptr<const PairMatches> pair() const { return pair_; }

  // One method's flags (HomingVector::flags, parallel to pair->correspondences) colour the
  // lines; `method` names it in the legend. A size mismatch is treated as no flags (all Kept).
  void setFlags(std::vector<MatchFlags> flags, const QString& method);
  void clearFlags();
  // Replaces the content (drops the pair), e.g. "Matching…" or an error.
  void showMessage(const QString& text);
  QString message() const;  // the message shown instead of a pair, "" while a pair shows

  void setCategoryVisible(MatchCategory c, bool visible);
  bool categoryVisible(MatchCategory c) const;
  int lineCount() const;                 // lines currently visible
  int lineCount(MatchCategory c) const;  // lines of that category, visible or not
  // The category match `index` is drawn in (Kept without a pair or for a bad index).
  MatchCategory category(int index) const;

  // Index into pair->correspondences; -1 (or any bad index) clears. Highlights both features
  // and the line and keeps it in view; does NOT emit matchSelected.
  void selectMatch(int index);
  int selectedMatch() const { return selected_; }

  QString hoverText() const { return hover_text_; }
  // Scene position of match `index`'s home (or current) feature; nullopt for a bad index.
  // Map it to the screen with graphicsView()->mapFromScene.
  std::optional<QPointF> featureScenePos(int index, bool home) const;

  QGraphicsView* graphicsView() const { return view_; }
  void fitToWindow();
  bool fitsWindow() const { return fit_; }

  // The whole scene at image resolution (export, screenshots).
  QImage renderImage() const;
  // The whole scene into any painter (SVG/PDF export), aspect kept, centred in `target`.
  void paintScene(QPainter& painter, const QRectF& target) const;

 signals:
  void matchSelected(int index);  // the user clicked a feature or line (-1: empty space)
  void featureHovered(const QString& text);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  // Where one image sits in the scene: scene = origin + scale * pixel.
  struct Placement {
    QPointF origin;
    double scale = 1.0;
    QPointF toScene(double u, double v) const { return origin + scale * QPointF(u, v); }
  };

  void layoutImages();
  void rebuildLines();
  void updateLegend();
  void updateSelection();
  void setContentVisible(bool visible);
  void setHoverText(const QString& text);
  double zoom() const;
  void zoomAt(QPoint view_pos, double factor);
  // Nearest visible feature within the hit radius of a viewport position: match index and
  // side, or -1.
  int nearestFeature(QPoint view_pos, bool* home) const;
  int nearestLine(QPoint view_pos) const;
  QString describeMatch(int index, bool home_side) const;

  QGraphicsView* view_;
  QGraphicsScene* scene_;
  QLabel* method_label_;
  QLabel* hover_label_;
  std::array<QToolButton*, kMatchCategoryCount> buttons_{};
  QGraphicsPixmapItem* home_pixmap_ = nullptr;
  QGraphicsPixmapItem* current_pixmap_ = nullptr;
  std::array<MatchLinesItem*, kMatchCategoryCount> lines_{};
  QGraphicsPathItem* selection_ = nullptr;
  QGraphicsSimpleTextItem* message_ = nullptr;

  std::shared_ptr<const PairMatches> pair_;
  std::vector<MatchFlags> flags_;
  QString method_;
  Placement home_place_, current_place_;
  std::vector<MatchCategory> categories_;  // parallel to pair_->correspondences
  std::array<int, kMatchCategoryCount> counts_{};
  std::array<bool, kMatchCategoryCount> visible_{};
  int selected_ = -1;
  QString hover_text_;
  bool fit_ = true;  // refit on resize until the user zooms
  QPoint press_pos_;
  bool pressed_ = false;
};

}  // namespace hl
