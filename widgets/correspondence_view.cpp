// CorrespondenceView's scene: the images, lines by category, legend, selection and export.
// Zoom, hit testing and mouse events are in correspondence_view_input.cpp.
#include "widgets/correspondence_view.h"

#include <algorithm>
#include <cmath>

#include <QGraphicsItem>
#include <QGraphicsPathItem>
#include <QGraphicsPixmapItem>
#include <QGraphicsScene>
#include <QGraphicsSimpleTextItem>
#include <QGraphicsView>
#include <QHBoxLayout>
#include <QLabel>
#include <QPaintEngine>
#include <QPainter>
#include <QPainterPath>
#include <QPen>
#include <QPixmap>
#include <QToolButton>
#include <QVBoxLayout>

#include "widgets/cvmat_qimage.h"

namespace hl {

namespace {
constexpr double kSelectionRadius = 6.0;  // scene px (image pixels of the home view)
const QColor kBackground(48, 48, 52);
const QColor kSelection(255, 255, 255);

QIcon swatch(const QColor& colour) {
  QPixmap p(12, 12);
  p.fill(colour);
  return QIcon(p);
}

}  // namespace

// All lines of one category, with a dot at each end, painted in one go.
class MatchLinesItem : public QGraphicsItem {
 public:
  explicit MatchLinesItem(const QColor& colour) : line_pen_(colour, 1.0), dot_pen_(colour, kDotPx) {
    // Cosmetic (constant screen width at any zoom) and 1 px wide: Qt's fast cosmetic stroker.
    line_pen_.setCosmetic(true);
    dot_pen_.setCosmetic(true);
    dot_pen_.setCapStyle(Qt::RoundCap);  // a wide point is a dot
    // On screen the dots are blits of one small image: stroking thousands of wide points
    // costs more than all the lines together.
    const int side = static_cast<int>(std::ceil(kDotPx)) + 2;
    dot_ = QImage(side, side, QImage::Format_ARGB32_Premultiplied);
    dot_.fill(Qt::transparent);
    QPainter p(&dot_);
    p.setRenderHint(QPainter::Antialiasing);
    p.setPen(Qt::NoPen);
    p.setBrush(colour);
    p.drawEllipse(QRectF(side / 2.0 - kDotPx / 2, side / 2.0 - kDotPx / 2, kDotPx, kDotPx));
  }

  void setLines(std::vector<QLineF> lines) {
    prepareGeometryChange();
    lines_ = std::move(lines);
    ends_.clear();
    ends_.reserve(2 * lines_.size());
    QRectF r;
    for (const QLineF& l : lines_) {
      ends_.push_back(l.p1());
      ends_.push_back(l.p2());
      r = r.united(QRectF(l.p1(), l.p2()).normalized());
    }
    // Cosmetic pens reach a few screen pixels beyond the geometry.
    rect_ = lines_.empty() ? QRectF() : r.adjusted(-4, -4, 4, 4);
  }

  QRectF boundingRect() const override { return rect_; }

  void paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) override {
    if (lines_.empty()) return;
    painter->setPen(line_pen_);
    painter->drawLines(lines_.data(), static_cast<int>(lines_.size()));
    if (painter->paintEngine()->type() != QPaintEngine::Raster) {  // SVG, PDF: real vector dots
      painter->setPen(dot_pen_);
      painter->drawPoints(ends_.data(), static_cast<int>(ends_.size()));
      return;
    }
    const QTransform to_device = painter->worldTransform();
    const QPointF half(dot_.width() / 2.0, dot_.height() / 2.0);
    painter->save();
    painter->resetTransform();
    for (const QPointF& e : ends_) painter->drawImage(to_device.map(e) - half, dot_);
    painter->restore();
  }

 private:
  static constexpr double kDotPx = 3.5;  // screen px across a feature's dot
  QPen line_pen_, dot_pen_;
  QImage dot_;
  std::vector<QLineF> lines_;
  std::vector<QPointF> ends_;
  QRectF rect_;
};

CorrespondenceView::CorrespondenceView(QWidget* parent)
    : QWidget(parent),
      view_(new QGraphicsView),
      scene_(new QGraphicsScene(this)),
      method_label_(new QLabel),
      hover_label_(new QLabel) {
  scene_->setItemIndexMethod(QGraphicsScene::NoIndex);  // a handful of items; hit tests are our own
  scene_->setBackgroundBrush(kBackground);              // part of renderImage, unlike the view's brush
  home_pixmap_ = scene_->addPixmap({});
  current_pixmap_ = scene_->addPixmap({});
  for (QGraphicsPixmapItem* p : {home_pixmap_, current_pixmap_}) {
    p->setOffset(-0.5, -0.5);  // pixel centres at integer scene coordinates, as OpenCV's
    p->setTransformationMode(Qt::SmoothTransformation);
  }
  // Drawn bottom to top: kept, no depth, filtered, outlier, used (what the method used on top).
  const std::array<double, kMatchCategoryCount> z = {5, 4, 3, 2, 1};
  for (std::size_t i = 0; i < lines_.size(); ++i) {
    lines_[i] = new MatchLinesItem(categoryColour(categoryAt(static_cast<int>(i))));
    lines_[i]->setZValue(z[i]);
    scene_->addItem(lines_[i]);
    visible_[i] = true;
  }
  QPen sel(kSelection, 3.0);
  sel.setCosmetic(true);
  selection_ = scene_->addPath({}, sel);
  selection_->setZValue(10);
  message_ = scene_->addSimpleText({});
  message_->setBrush(QColor(200, 200, 200));
  message_->setZValue(20);

  view_->setScene(scene_);
  view_->setInteractive(false);  // no item receives events: hover and click are resolved here
  view_->setDragMode(QGraphicsView::ScrollHandDrag);
  view_->setTransformationAnchor(QGraphicsView::NoAnchor);  // zoomAt anchors at the mouse itself
  view_->setResizeAnchor(QGraphicsView::AnchorViewCenter);
  view_->setRenderHint(QPainter::Antialiasing);
  view_->setBackgroundBrush(kBackground);
  view_->setMouseTracking(true);
  view_->viewport()->setMouseTracking(true);
  view_->viewport()->installEventFilter(this);
  view_->setMinimumSize(64, 48);

  // The title on its own line and allowed to shrink, so the view never forces the window wider
  // than the category buttons (a 1280-pixel window beside the docks).
  method_label_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  auto* legend = new QHBoxLayout;
  legend->setContentsMargins(0, 0, 0, 0);
  for (int i = 0; i < kMatchCategoryCount; ++i) {
    const MatchCategory c = categoryAt(i);
    auto* b = new QToolButton;
    b->setCheckable(true);
    b->setChecked(true);
    b->setAutoRaise(true);
    b->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    b->setIcon(swatch(categoryColour(c)));
    b->setToolTip(tr("Show or hide the %1 matches").arg(categoryName(c)));
    connect(b, &QToolButton::toggled, this, [this, c](bool on) { setCategoryVisible(c, on); });
    buttons_[static_cast<std::size_t>(i)] = b;
    legend->addWidget(b);
  }
  legend->addStretch(1);

  // Long descriptions must not widen the panel.
  hover_label_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  hover_label_->setTextInteractionFlags(Qt::TextSelectableByMouse);

  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(2);
  layout->addWidget(method_label_);
  layout->addLayout(legend);
  layout->addWidget(view_, 1);
  layout->addWidget(hover_label_);
  showMessage(tr("No matches"));
}

void CorrespondenceView::setPair(std::shared_ptr<const PairMatches> pair) {
  if (!pair) {
    showMessage(tr("No matches"));
    return;
  }
  pair_ = std::move(pair);
  flags_.clear();
  method_.clear();
  selected_ = -1;
  message_->setVisible(false);
  layoutImages();
  rebuildLines();
  setContentVisible(true);
  updateSelection();
  setHoverText({});
  fitToWindow();
}

void CorrespondenceView::setFlags(std::vector<MatchFlags> flags, const QString& method) {
  flags_ = std::move(flags);
  method_ = method;
  rebuildLines();
}

void CorrespondenceView::clearFlags() { setFlags({}, {}); }

QString CorrespondenceView::message() const { return message_->isVisible() ? message_->text() : QString(); }

void CorrespondenceView::showMessage(const QString& text) {
  pair_.reset();
  flags_.clear();
  method_.clear();
  selected_ = -1;
  rebuildLines();
  updateSelection();
  setContentVisible(false);
  setHoverText({});
  message_->setText(text);
  message_->setVisible(true);
  const QRectF r = message_->boundingRect();
  message_->setPos(-r.width() / 2, -r.height() / 2);
  scene_->setSceneRect(message_->sceneBoundingRect());
  view_->resetTransform();
  fit_ = true;
}

void CorrespondenceView::setContentVisible(bool visible) {
  home_pixmap_->setVisible(visible);
  current_pixmap_->setVisible(visible);
  for (std::size_t i = 0; i < lines_.size(); ++i) lines_[i]->setVisible(visible && visible_[i]);
  selection_->setVisible(visible);
}

void CorrespondenceView::layoutImages() {
  const QImage home = matToQImage(pair_->home_view.image);
  const QImage current = matToQImage(pair_->current_view.image);
  home_pixmap_->setPixmap(QPixmap::fromImage(home));
  current_pixmap_->setPixmap(QPixmap::fromImage(current));
  const double hw = std::max(1, home.width()), hh = std::max(1, home.height());
  const double cw = std::max(1, current.width());
  // Similar widths are centred as they are; very different ones (another camera) are scaled
  // to the home width so that neither image becomes a sliver.
  const double ratio = cw / hw;
  const double cs = ratio < 0.8 || ratio > 1.25 ? hw / cw : 1.0;
  const double width = std::max(hw, cw * cs);
  const double gap = std::max(16.0, 0.25 * hh);  // room for the lines to show their slope
  home_place_ = {QPointF((width - hw) / 2 + 0.5, 0.5), 1.0};
  current_place_ = {QPointF((width - cw * cs) / 2 + 0.5 * cs, hh + gap + 0.5 * cs), cs};
  home_pixmap_->setPos(home_place_.origin);
  home_pixmap_->setScale(home_place_.scale);
  current_pixmap_->setPos(current_place_.origin);
  current_pixmap_->setScale(current_place_.scale);
  scene_->setSceneRect(home_pixmap_->sceneBoundingRect().united(current_pixmap_->sceneBoundingRect()));
}

MatchCategory CorrespondenceView::category(int index) const {
  if (index < 0 || static_cast<std::size_t>(index) >= categories_.size()) return MatchCategory::Kept;
  return categories_[static_cast<std::size_t>(index)];
}

void CorrespondenceView::rebuildLines() {
  counts_.fill(0);
  categories_.clear();
  std::array<std::vector<QLineF>, kMatchCategoryCount> lines;
  if (pair_) {
    const auto& matches = pair_->correspondences;
    const bool use_flags = flags_.size() == matches.size();
    categories_.reserve(matches.size());
    for (std::size_t k = 0; k < matches.size(); ++k) {
      const MatchCategory c = use_flags ? matchCategory(flags_[k]) : MatchCategory::Kept;
      categories_.push_back(c);
      const auto i = static_cast<std::size_t>(c);
      ++counts_[i];
      const QPointF h = home_place_.toScene(matches[k].home.pixel.x, matches[k].home.pixel.y);
      const QPointF p = current_place_.toScene(matches[k].current.pixel.x, matches[k].current.pixel.y);
      lines[i].emplace_back(h, p);
    }
  }
  for (std::size_t i = 0; i < lines.size(); ++i) lines_[i]->setLines(std::move(lines[i]));
  updateLegend();
}

void CorrespondenceView::updateLegend() {
  QString title;
  if (pair_) {
    const auto kept = pair_->correspondences.size();
    const auto candidates = pair_->result.matches.size();
    // KLT tracks (a tracked playback step) come without matcher candidates.
    title = candidates == 0 && kept > 0 ? tr("%1 tracked correspondences").arg(kept)
                                        : tr("%1 of %2 candidates kept").arg(kept).arg(candidates);
    if (!method_.isEmpty()) {
      const bool fits = flags_.size() == kept;
      title += fits ? tr(" · %1:").arg(method_) : tr(" · %1: flags do not fit these matches").arg(method_);
    }
  }
  method_label_->setText(title);
  for (std::size_t i = 0; i < buttons_.size(); ++i) {
    buttons_[i]->setText(QStringLiteral("%1 %2").arg(categoryName(categoryAt(static_cast<int>(i)))).arg(counts_[i]));
    buttons_[i]->setEnabled(counts_[i] > 0);
  }
}

void CorrespondenceView::setCategoryVisible(MatchCategory c, bool visible) {
  const auto i = static_cast<std::size_t>(c);
  visible_[i] = visible;
  lines_[i]->setVisible(visible && pair_ != nullptr);
  if (buttons_[i]->isChecked() != visible) buttons_[i]->setChecked(visible);  // re-enters once, harmlessly
}

bool CorrespondenceView::categoryVisible(MatchCategory c) const { return visible_[static_cast<std::size_t>(c)]; }

int CorrespondenceView::lineCount() const {
  int n = 0;
  for (std::size_t i = 0; i < counts_.size(); ++i)
    if (visible_[i]) n += counts_[i];
  return n;
}

int CorrespondenceView::lineCount(MatchCategory c) const { return counts_[static_cast<std::size_t>(c)]; }

std::optional<QPointF> CorrespondenceView::featureScenePos(int index, bool home) const {
  if (!pair_ || index < 0 || static_cast<std::size_t>(index) >= pair_->correspondences.size()) return std::nullopt;
  const Correspondence& m = pair_->correspondences[static_cast<std::size_t>(index)];
  return home ? home_place_.toScene(m.home.pixel.x, m.home.pixel.y)
              : current_place_.toScene(m.current.pixel.x, m.current.pixel.y);
}

void CorrespondenceView::selectMatch(int index) {
  const bool valid = pair_ && index >= 0 && static_cast<std::size_t>(index) < pair_->correspondences.size();
  selected_ = valid ? index : -1;
  updateSelection();
  if (valid) {
    const QRectF r = QRectF(*featureScenePos(index, true), *featureScenePos(index, false)).normalized();
    view_->ensureVisible(r, 20, 20);
  }
}

void CorrespondenceView::updateSelection() {
  QPainterPath path;
  if (selected_ >= 0) {
    const QPointF h = *featureScenePos(selected_, true), c = *featureScenePos(selected_, false);
    path.moveTo(h);
    path.lineTo(c);
    path.addEllipse(h, kSelectionRadius, kSelectionRadius);
    path.addEllipse(c, kSelectionRadius, kSelectionRadius);
  }
  selection_->setPath(path);
}

QImage CorrespondenceView::renderImage() const {
  const QRectF source = scene_->sceneRect();
  QImage image(std::max(1, static_cast<int>(std::ceil(source.width()))),
               std::max(1, static_cast<int>(std::ceil(source.height()))), QImage::Format_RGB32);
  image.fill(kBackground);
  QPainter painter(&image);
  paintScene(painter, QRectF(image.rect()));
  return image;
}

void CorrespondenceView::paintScene(QPainter& painter, const QRectF& target) const {
  painter.setRenderHint(QPainter::Antialiasing);
  painter.setRenderHint(QPainter::SmoothPixmapTransform);
  scene_->render(&painter, target, scene_->sceneRect(), Qt::KeepAspectRatio);
}

}  // namespace hl
