#include "widgets/map_legend.h"

#include <algorithm>
#include <cmath>

#include <QLinearGradient>

#include "geometry/angles.h"
#include "widgets/map_painter.h"
#include "widgets/map_symbols.h"

namespace hl {

namespace {

enum class Symbol {
  None,
  Snapshot,
  Home,
  Current,
  Vector,
  Failed,
  Wall,
  Path,
  Start,
  RunHome,
  Cursor,
  StepVector,
  Collision,
  Echo,
  Histogram,
  Valley,
  Travel
};

struct Row {
  QString label;
  Symbol symbol = Symbol::None;
  std::optional<MapLayer> layer;  // a header with a check box
  bool header = false;
  bool colour_bar = false;
  QColor colour;
  bool dashed = false;
  bool note = false;  // plain text over the whole width, wrapped to two lines
};

constexpr double kColourBarHeight = 64.0;  // px
constexpr double kSymbolWidth = 26.0;      // px, the symbol column

const PlaybackStep* cursorStep(const MapScene& s) {
  if (!s.run || s.cursor < 0 || s.cursor >= static_cast<int>(s.run->steps.size())) return nullptr;
  return &s.run->steps[static_cast<size_t>(s.cursor)];
}

std::vector<Row> rows(const MapScene& s) {
  std::vector<Row> out;
  auto header = [&](const QString& label, std::optional<MapLayer> layer) {
    out.push_back({label, Symbol::None, layer, true, false, {}, false});
  };
  auto symbol = [&](const QString& label, Symbol sym) { out.push_back({label, sym, {}, false, false, {}, false}); };
  if (drawnSnapshotCount(s) > 0) {
    header(QObject::tr("Dataset"), std::nullopt);
    symbol(QObject::tr("snapshot"), Symbol::Snapshot);
    if (snapshotDrawn(s, s.home)) symbol(QObject::tr("home"), Symbol::Home);
    if (snapshotDrawn(s, s.current)) symbol(QObject::tr("current view"), Symbol::Current);
  }
  if (!s.vectors.empty() && snapshotDrawn(s, s.current)) {
    header(QObject::tr("Pair vectors"), MapLayer::Vectors);
    if (s.show_vectors)
      for (const MapVector& v : s.vectors)
        out.push_back({v.label, Symbol::Vector, {}, false, false, v.colour, v.truth});
  }
  if (!s.field.empty()) {
    header(QObject::tr("Field"), MapLayer::Field);
    if (s.show_field) {
      if (!s.field_title.isEmpty()) out.push_back({s.field_title, Symbol::None, {}, false, false, {}, false, true});
      out.push_back({QObject::tr("angular error, deg"), Symbol::None, {}, false, true, {}, false});
      if (std::any_of(s.field.begin(), s.field.end(), [](const FieldRow& r) { return !r.direction; }))
        symbol(QObject::tr("failed cell"), Symbol::Failed);
    }
  }
  if (s.run) {
    header(QObject::tr("Playback"), MapLayer::Run);
    if (s.show_run) {
      if (!s.run_map.empty()) symbol(QObject::tr("walls, obstacles"), Symbol::Wall);
      symbol(QObject::tr("path, dots: views"), Symbol::Path);
      symbol(QObject::tr("start"), Symbol::Start);
      symbol(QObject::tr("home"), Symbol::RunHome);
      if (std::any_of(s.run->steps.begin(), s.run->steps.end(), [](const PlaybackStep& k) { return k.collided; }))
        symbol(QObject::tr("collision"), Symbol::Collision);
      if (const PlaybackStep* step = cursorStep(s)) {
        symbol(QObject::tr("robot at the step"), Symbol::Cursor);
        if (step->vector.ok()) symbol(QObject::tr("homing vector"), Symbol::StepVector);
        if (step->sonar) {
          symbol(QObject::tr("sonar echo"), Symbol::Echo);
          symbol(QObject::tr("sonar histogram"), Symbol::Histogram);
          symbol(QObject::tr("free valley"), Symbol::Valley);
        }
        if (step->travel) symbol(QObject::tr("travel heading"), Symbol::Travel);
      }
    }
  }
  return out;
}

double rowHeight(const Row& r, const QFontMetricsF& fm) {
  if (r.note) return 2 * fm.height() + 3;
  return r.colour_bar ? kColourBarHeight + 4 : fm.height() + (r.header ? 8 : 3);
}

void drawSymbol(QPainter& p, const Row& r, const QRectF& cell) {
  const QPointF c = cell.center();
  const QPointF left(cell.left() + 2, c.y()), right(cell.right() - 2, c.y());
  p.save();
  switch (r.symbol) {
    case Symbol::Snapshot: drawMapSnapshot(p, c); break;
    case Symbol::Home: drawMapHome(p, c); break;
    case Symbol::Current: drawMapRobot(p, c, 0.0, kMapCurrentRobotColour); break;
    case Symbol::Vector: drawMapArrow(p, left, right, r.colour, 2.2, 8, r.dashed); break;
    case Symbol::Failed: drawMapCross(p, c, 3.0, kMapFailedColour, 1.5); break;
    case Symbol::Wall:
      p.setPen(QPen(kMapWallColour, 1.5));
      p.drawLine(left, right);
      break;
    case Symbol::Path:
      p.setPen(QPen(kMapTrackColour, 1.6));
      p.drawLine(left, right);
      p.setPen(Qt::NoPen);
      p.setBrush(kMapTrackColour);
      p.drawEllipse(c, 2.5, 2.5);
      break;
    case Symbol::Start: drawMapRunStart(p, c); break;
    case Symbol::RunHome: drawMapRunHome(p, c); break;
    case Symbol::Cursor: drawMapRobot(p, c, 0.0, kMapCursorColour); break;
    case Symbol::StepVector: drawMapArrow(p, left, right, kMapTrackColour.darker(140), 2.2, 8); break;
    case Symbol::Collision: drawMapCross(p, c, 5.0, kMapCollisionColour, 2.0); break;
    case Symbol::Echo: {
      p.setPen(QPen(kMapSonarEchoColour, 1.5));
      p.setBrush(Qt::NoBrush);
      const QRectF arc(c.x() - 18, c.y() - 4, 36, 24);  // a short arc, as an echo is drawn
      p.drawArc(arc, 50 * 16, 80 * 16);
      break;
    }
    case Symbol::Histogram:
      p.setPen(Qt::NoPen);
      p.setBrush(kMapHistogramColour);
      p.drawRect(QRectF(cell.left() + 4, c.y() - 5, cell.width() - 8, 10));
      break;
    case Symbol::Valley:
      p.setPen(QPen(kMapValleyColour, 3.0, Qt::SolidLine, Qt::FlatCap));
      p.drawLine(left, right);
      break;
    case Symbol::Travel: drawMapArrow(p, left, right, kMapTravelColour, 2.5, 8); break;
    case Symbol::None: break;
  }
  p.restore();
}

void drawColourBar(QPainter& p, const QRectF& row, const QFontMetricsF& fm, const QString& label) {
  // errorColour is piecewise linear through three anchors, so three gradient stops are exact.
  const QRectF bar(row.left() + 8, row.top() + 2, 12, kColourBarHeight);
  QLinearGradient g(bar.topLeft(), bar.bottomLeft());
  for (const double f : {0.0, 0.5, 1.0}) g.setColorAt(f, mapErrorColour(f * kPi));
  p.setPen(QPen(Qt::black, 0.8));
  p.setBrush(g);
  p.drawRect(bar);
  for (const int d : {0, 90, 180})
    p.drawText(QPointF(bar.right() + 4, bar.top() + bar.height() * d / 180.0 + fm.ascent() / 2 - 1),
               QString::number(d));
  p.drawText(QRectF(bar.right() + 34, bar.top(), row.right() - bar.right() - 36, bar.height()),
             Qt::AlignLeft | Qt::AlignVCenter | Qt::TextWordWrap, label);
}

// Rows end above the scale bar and the line that says how many did not fit.
double rowsBottom(const QRectF& legend, const QFontMetricsF& fm) { return legend.bottom() - 2 * fm.height() - 22; }

// 1, 2 or 5 times a power of ten, close to `length`.
double niceLength(double length) {
  const double e = std::pow(10.0, std::floor(std::log10(length)));
  for (const double m : {1.0, 2.0, 5.0})
    if (m * e >= 0.7 * length) return m * e;
  return 10.0 * e;
}

void drawScaleBar(QPainter& p, const QRectF& legend, double scale, const QFontMetricsF& fm) {
  if (!(scale > 0)) return;
  const QString unit = QStringLiteral(" m");
  const double room = legend.width() - 16 - fm.horizontalAdvance("0.005" + unit) - 6;
  if (room < 20) return;
  const double metres = niceLength(0.8 * room / scale);
  const double len = std::min(metres * scale, room), x = legend.left() + 8, y = legend.bottom() - 10;
  p.setPen(QPen(Qt::black, 2, Qt::SolidLine, Qt::FlatCap));
  p.drawLine(QPointF(x, y), QPointF(x + len, y));
  p.drawLine(QPointF(x, y - 4), QPointF(x, y + 1));
  p.drawLine(QPointF(x + len, y - 4), QPointF(x + len, y + 1));
  p.drawText(QPointF(x + len + 6, y + 4), QString::number(metres, 'g', 3) + unit);
}

}  // namespace

MapLayout mapLayout(const MapScene& scene, const QRectF& target) {
  if (target.width() < 320 || rows(scene).empty()) return {target, {}};
  const double w = std::clamp(0.3 * target.width(), 140.0, 220.0);
  return {QRectF(target.left(), target.top(), target.width() - w, target.height()),
          QRectF(target.right() - w, target.top(), w, target.height())};
}

bool mapLayerShown(const MapScene& scene, MapLayer layer) {
  switch (layer) {
    case MapLayer::Vectors: return scene.show_vectors;
    case MapLayer::Field: return scene.show_field;
    case MapLayer::Run: return scene.show_run;
  }
  return true;
}

std::vector<QString> mapLegendLabels(const MapScene& scene) {
  std::vector<QString> out;
  for (const Row& r : rows(scene)) out.push_back(r.label);
  return out;
}

void drawMapLegend(QPainter& p, const MapScene& scene, const QRectF& legend, double scale) {
  if (legend.isEmpty()) return;
  p.save();
  p.setClipRect(legend);
  p.fillRect(legend, Qt::white);
  p.setPen(QPen(QColor(200, 200, 200), 1));
  p.drawLine(legend.topLeft(), legend.bottomLeft());
  const QFont plain = p.font();
  QFont bold = plain;
  bold.setBold(true);
  const QFontMetricsF fm(plain, p.device()), fmb(bold, p.device());
  double y = legend.top() + 4;
  const std::vector<Row> all = rows(scene);
  for (size_t k = 0; k < all.size(); ++k) {
    const Row& r = all[k];
    const double h = rowHeight(r, fm);
    if (y + h > rowsBottom(legend, fm)) {  // a short map: say what is left out rather than overlap
      p.setFont(plain);
      p.setPen(Qt::black);
      p.drawText(QRectF(legend.left() + 6, y, legend.width() - 12, fm.height() + 3), Qt::AlignLeft | Qt::AlignVCenter,
                 QObject::tr("… %1 more (a taller map shows them)").arg(all.size() - k));
      break;
    }
    const QRectF row(legend.left() + 4, y, legend.width() - 8, h);
    y += h;
    if (r.colour_bar) {
      p.setFont(plain);
      drawColourBar(p, row, fm, r.label);
      continue;
    }
    if (r.note) {
      p.setFont(plain);
      p.setPen(Qt::black);
      p.drawText(row.adjusted(2, 0, 0, 0), Qt::AlignLeft | Qt::AlignVCenter | Qt::TextWordWrap, r.label);
      continue;
    }
    double text_x = row.left() + kSymbolWidth + 4;
    if (r.header) {
      text_x = row.left() + (r.layer ? 18 : 2);
      if (r.layer) {  // the check box
        const QRectF box(row.left() + 2, row.bottom() - 4 - fm.height() / 2 - 5, 10, 10);
        p.setPen(QPen(Qt::black, 1));
        p.setBrush(Qt::white);
        p.drawRect(box);
        if (mapLayerShown(scene, *r.layer)) {
          p.setPen(QPen(Qt::black, 1.6));
          p.drawLine(box.topLeft() + QPointF(2, 5), box.topLeft() + QPointF(4.5, 8));
          p.drawLine(box.topLeft() + QPointF(4.5, 8), box.topLeft() + QPointF(8.5, 2));
        }
      }
    } else {
      drawSymbol(p, r, QRectF(row.left(), row.top(), kSymbolWidth, row.height()));
    }
    p.setFont(r.header ? bold : plain);
    p.setPen(Qt::black);
    const QFontMetricsF& m = r.header ? fmb : fm;
    const QRectF text(text_x, row.top(), row.right() - text_x, row.height() - (r.header ? 2 : 0));
    p.drawText(text, Qt::AlignLeft | (r.header ? Qt::AlignBottom : Qt::AlignVCenter),
               m.elidedText(r.label, Qt::ElideRight, text.width()));
  }
  p.setFont(plain);
  drawScaleBar(p, legend, scale, fm);
  p.restore();
}

std::optional<MapLayer> mapLegendToggleAt(const MapScene& scene, const QRectF& legend, const QPointF& pos,
                                          const QFontMetricsF& fm) {
  if (legend.isEmpty() || !legend.contains(pos)) return std::nullopt;
  double y = legend.top() + 4;
  for (const Row& r : rows(scene)) {
    const double h = rowHeight(r, fm);
    if (y + h > rowsBottom(legend, fm)) break;  // not drawn (drawMapLegend)
    if (pos.y() >= y && pos.y() < y + h) return r.layer;
    y += h;
  }
  return std::nullopt;
}

}  // namespace hl
