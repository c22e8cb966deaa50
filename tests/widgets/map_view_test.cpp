// The map view (widgets/map_view.h, map_painter.h) and the export helper (view_export.h):
// a real alv field over room-panorama drawn with the CLI's error colours, clicks and hover on
// snapshot positions, the playback cursor, set filters, zoom, and PNG/SVG/PDF exports.
// Pixels are sampled where the painter's own transform puts things, so each check fails
// when an element is missing, misplaced or miscoloured.
#include <gtest/gtest.h>

#include <cstdio>

#include <cmath>
#include <memory>
#include <set>

#include <QFile>
#include <QSignalSpy>
#include <QTest>
#include <QWheelEvent>

#include "dataset/load.h"
#include "eval/field_report.h"
#include "eval/grid_field.h"
#include "geometry/angles.h"
#include "testing.h"
#include "widgets/map_view.h"
#include "widgets/view_export.h"

namespace hl {
namespace {

const char* const kHome = "g_4_8";  // a central cell of the 10 x 17 room grid

class MapViewTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    room_ = std::make_shared<const Dataset>(loadDataset(test::sourceRoot() / "datasets/room-panorama"));
    GridFieldOptions o;
    o.methods = {"alv"};
    o.threads = 2;
    rows_ = new std::vector<FieldRow>(computeGridField(*room_, {kHome}, o, nullptr, nullptr));
  }
  static void TearDownTestSuite() {
    delete rows_;
    rows_ = nullptr;
    room_.reset();
  }
  static int indexOf(const std::string& id) {
    for (size_t k = 0; k < room_->snapshots.size(); ++k)
      if (room_->snapshots[k].id == id) return static_cast<int>(k);
    return -1;
  }
  static QPointF screenOf(const MapTransform& t, int snapshot) {
    const Pose& g = *room_->snapshots[static_cast<size_t>(snapshot)].ground_truth;
    return t.toScreen(Eigen::Vector2d(g.x, g.y));
  }
  static inline std::shared_ptr<const Dataset> room_;
  static inline std::vector<FieldRow>* rows_ = nullptr;
};

bool near(QColor a, QColor b, int tol) {
  return std::abs(a.red() - b.red()) <= tol && std::abs(a.green() - b.green()) <= tol &&
         std::abs(a.blue() - b.blue()) <= tol;
}

int countColour(const QImage& image, QColor c) {
  const QImage im = image.convertToFormat(QImage::Format_RGB32);
  int n = 0;
  for (int y = 0; y < im.height(); ++y)
    for (int x = 0; x < im.width(); ++x) n += QColor(im.pixel(x, y)) == c ? 1 : 0;
  return n;
}

QColor pixelAt(const QImage& image, QPointF p) { return QColor(image.pixel(p.toPoint())); }

// Inside the arrow head of a field row as paintMap draws it (head = 0.3 of the arrow,
// sampled at its centroid, 0.2 arrow lengths behind the tip).
QPointF headCentroid(const MapTransform& t, const FieldRow& r, double spacing) {
  const double arrow = 0.8 * spacing * t.scale;
  const QPointF c = t.toScreen(r.position), u(std::cos(*r.direction), -std::sin(*r.direction));
  return c + (0.5 - 0.2) * arrow * u;
}

TEST_F(MapViewTest, RealFieldArrowsInErrorColours) {
  ASSERT_EQ(rows_->size(), 169u);
  int with_direction = 0;
  for (const FieldRow& r : *rows_) with_direction += r.direction ? 1 : 0;
  ASSERT_GE(with_direction, 165);  // measured (this test): alv gives a direction on all 169 cells
  MapView view;
  view.setDataset(room_);
  view.setHome(indexOf(kHome));
  view.setField(*rows_, "alv, home g_4_8");
  EXPECT_EQ(view.fieldArrowCount(), with_direction);
  EXPECT_EQ(fieldArrowCount(view.scene()), with_direction);

  const QSize size(900, 1400);
  const QImage image = view.renderImage(size);
  const MapTransform t = mapTransform(view.scene(), QRectF(QPointF(0, 0), QSizeF(size)));
  const double spacing = std::min(room_->grid->spacing.x(), room_->grid->spacing.y());
  int matched = 0;
  std::set<QRgb> colours;
  for (const FieldRow& r : *rows_) {
    if (!r.direction) continue;
    const QColor want = mapErrorColour(r.error.value_or(kPi));
    const auto c = errorColour(r.error.value_or(kPi));
    ASSERT_EQ(want, QColor(c[0], c[1], c[2]));  // the CLI's scale
    colours.insert(want.rgb());
    if (near(pixelAt(image, headCentroid(t, r, spacing)), want, 3)) ++matched;
  }
  std::printf("[ measured ] %d arrows, %d heads in their colour, %zu colours\n", with_direction, matched,
              colours.size());
  // Measured (this test): every head in its colour (none under the legend, the title or the
  // home ring at this size), 52 colours.
  EXPECT_GE(matched, with_direction - 2) << matched << " of " << with_direction;
  EXPECT_GT(colours.size(), 45u);  // the errors differ, so the colours do

  view.clearField();
  EXPECT_EQ(view.fieldArrowCount(), 0);
  const QImage empty = view.renderImage(size);
  int still = 0;
  for (const FieldRow& r : *rows_)
    if (r.direction && near(pixelAt(empty, headCentroid(t, r, spacing)), mapErrorColour(r.error.value_or(kPi)), 3))
      ++still;
  std::printf("[ measured ] %d heads' colours left after clearing\n", still);
  EXPECT_LE(still, 1);  // measured (this test): 0
}

TEST_F(MapViewTest, HandBuiltFieldColoursAndFailedCrosses) {
  // Rows at three cells: error 0 (green), 90 deg (yellow), 180 deg (red), and a failure.
  std::vector<FieldRow> rows;
  const GridLayout& g = *room_->grid;
  const double errors[3] = {0.0, kPi / 2, kPi};
  for (int k = 0; k < 4; ++k) {
    FieldRow r;
    r.cell = {2 + 2 * k, 4};
    r.position = g.position(r.cell);
    r.truth = 0.3;
    if (k < 3) {
      r.direction = 0.3 + errors[k];
      r.error = errors[k];
    } else {
      r.status = HomingStatus::TooFewMatches;
    }
    rows.push_back(r);
  }
  MapView view;
  view.setDataset(room_);
  view.setField(rows, "hand");
  EXPECT_EQ(view.fieldArrowCount(), 3);
  const QSize size(900, 1400);
  const QImage image = view.renderImage(size);
  const MapTransform t = mapTransform(view.scene(), QRectF(QPointF(0, 0), QSizeF(size)));
  const QColor green(26, 152, 80), yellow(230, 184, 0), red(215, 48, 39);
  EXPECT_TRUE(near(pixelAt(image, headCentroid(t, rows[0], 0.3)), green, 3));
  EXPECT_TRUE(near(pixelAt(image, headCentroid(t, rows[1], 0.3)), yellow, 3));
  EXPECT_TRUE(near(pixelAt(image, headCentroid(t, rows[2], 0.3)), red, 3));
  // The failed row: a grey cross at its position, no arrow colour.
  const QColor failed = pixelAt(image, t.toScreen(rows[3].position));
  EXPECT_TRUE(near(failed, kMapFailedColour, 40)) << failed.name().toStdString();
}

TEST_F(MapViewTest, ClickAndHoverOnSnapshots) {
  MapView view;
  view.resize(600, 800);
  view.setDataset(room_);
  view.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&view));
  QSignalSpy clicked(&view, &MapView::snapshotClicked);
  QSignalSpy hovered(&view, &MapView::snapshotHovered);
  const MapTransform t = mapTransform(view.scene(), QRectF(view.rect()));

  const int a = indexOf("g_2_5"), b = indexOf("g_7_12");
  ASSERT_GE(a, 0);
  ASSERT_GE(b, 0);
  QTest::mouseClick(&view, Qt::LeftButton, Qt::NoModifier, (screenOf(t, a) + QPointF(3, -2)).toPoint());
  ASSERT_EQ(clicked.count(), 1);
  EXPECT_EQ(clicked.at(0).at(0).toInt(), a);
  EXPECT_EQ(clicked.at(0).at(1).value<Qt::KeyboardModifiers>(), Qt::NoModifier);
  QTest::mouseClick(&view, Qt::LeftButton, Qt::ShiftModifier, screenOf(t, b).toPoint());
  ASSERT_EQ(clicked.count(), 2);
  EXPECT_EQ(clicked.at(1).at(0).toInt(), b);
  EXPECT_EQ(clicked.at(1).at(1).value<Qt::KeyboardModifiers>(), Qt::ShiftModifier);
  // Far from every snapshot (the top left corner lies outside the grid): nothing.
  QTest::mouseClick(&view, Qt::LeftButton, Qt::NoModifier, QPoint(3, 3));
  EXPECT_EQ(clicked.count(), 2);
  // A hidden snapshot cannot be clicked.
  std::vector<bool> visible(room_->snapshots.size(), true);
  visible[static_cast<size_t>(a)] = false;
  view.setVisibleSnapshots(visible);
  QTest::mouseClick(&view, Qt::LeftButton, Qt::NoModifier, screenOf(t, a).toPoint());
  EXPECT_EQ(clicked.count(), 2);

  QTest::mouseMove(&view, screenOf(t, b).toPoint());
  ASSERT_GE(hovered.count(), 1);
  EXPECT_EQ(hovered.last().at(0).toInt(), b);
  QTest::mouseMove(&view, QPoint(3, 3));
  EXPECT_EQ(hovered.last().at(0).toInt(), -1);
}

// A hand-made run: four steps along a bend, each with sonar (an obstacle ahead-left) and a
// travel heading, the path denser than the steps, one collision.
std::shared_ptr<PlaybackRun> sampleRun() {
  auto run = std::make_shared<PlaybackRun>();
  run->method = "rhsv";
  run->home = Pose{.x = 2.0, .y = 1.0};
  run->start = Pose{.x = 0.0, .y = 0.0};
  const double xs[4] = {0.0, 0.6, 1.2, 1.6}, ys[4] = {0.0, 0.2, 0.7, 0.9};
  for (int k = 0; k < 4; ++k) {
    PlaybackStep s;
    s.step = k;
    s.pose = Pose{.x = xs[k], .y = ys[k], .heading = 0.4};
    s.vector.direction = 0.2;
    SonarRanges sonar;
    sonar.fill(4.0);
    sonar[1] = sonar[2] = 0.6;  // 50 and 30 degrees: obstacle ahead-left
    s.sonar = sonar;
    s.travel = -0.6;  // away from the obstacle
    s.collided = k == 1;
    run->steps.push_back(s);
  }
  for (int k = 0; k + 1 < 4; ++k)
    for (int i = 0; i < 5; ++i)
      run->path.push_back(Pose{.x = xs[k] + (xs[k + 1] - xs[k]) * i / 5.0, .y = ys[k] + (ys[k + 1] - ys[k]) * i / 5.0});
  run->path.push_back(run->steps.back().pose);
  run->final_pose = run->steps.back().pose;
  return run;
}

// A pale red pixel (the histogram's translucent bars) on the ray from `c` at world `angle`.
bool tintedAlongRay(const QImage& image, QPointF c, double angle) {
  for (double r = 10; r <= 80; r += 1) {
    const QColor q = pixelAt(image, c + r * QPointF(std::cos(angle), -std::sin(angle)));
    if (q.red() > 200 && q.red() - q.green() > 40 && std::abs(q.green() - q.blue()) < 15) return true;
  }
  return false;
}

TEST_F(MapViewTest, CursorFollowsTheRunSteps) {
  MapView view;
  view.resize(1020, 600);  // the map 800 px wide beside the legend: steps far enough apart that one's
                           // travel arrow and histogram do not meet the next one's dot or cross
  const auto run = sampleRun();
  view.setRun(run, {MapSegment{{-0.5, -0.5}, {2.5, -0.5}}, MapSegment{{2.5, -0.5}, {2.5, 1.5}}},
              SonarConfig::pioneer3at());
  EXPECT_EQ(view.cursorStep(), -1);
  EXPECT_EQ(view.cursorScreenPosition(), QPointF(-1, -1));
  const MapTransform t = mapTransform(view.scene(), QRectF(view.rect()));
  std::vector<QPointF> seen;
  for (int k = 0; k < 4; ++k) {
    SCOPED_TRACE(k);
    view.setCursorStep(k);
    EXPECT_EQ(view.cursorStep(), k);
    const Pose& p = run->steps[static_cast<size_t>(k)].pose;
    const QPointF at = view.cursorScreenPosition();
    const QPointF want = t.toScreen(Eigen::Vector2d(p.x, p.y));
    EXPECT_NEAR(at.x(), want.x(), 1e-9);
    EXPECT_NEAR(at.y(), want.y(), 1e-9);
    seen.push_back(at);
    // Drawn there: the cursor robot's colour at its centre, the travel heading's arrow
    // (robot frame travel + heading) beside it.
    const QImage image = view.grab().toImage();
    EXPECT_TRUE(near(pixelAt(image, at + QPointF(2, 2)), kMapCursorColour, 3));
    const double travel = p.heading + *run->steps[static_cast<size_t>(k)].travel;
    const QPointF on_travel = at + 50.0 * QPointF(std::cos(travel), -std::sin(travel));
    EXPECT_TRUE(near(pixelAt(image, on_travel), kMapTravelColour, 12))
        << pixelAt(image, on_travel).name().toStdString();
    // The polar histogram: a red tint towards the obstacle (sonars at 30 and 50 degrees),
    // none behind the robot, where every reading is far.
    EXPECT_TRUE(tintedAlongRay(image, at, p.heading + deg2rad(40)));
    EXPECT_FALSE(tintedAlongRay(image, at, p.heading + kPi));
  }
  // Screen distances follow world distances (equal aspect, y up).
  const double world = std::hypot(0.6, 0.2);
  EXPECT_NEAR(std::hypot(seen[1].x() - seen[0].x(), seen[1].y() - seen[0].y()), world * t.scale, 1e-6);
  EXPECT_LT(seen[2].y(), seen[1].y());  // y up: the later step is higher on the screen
  view.setCursorStep(99);
  EXPECT_EQ(view.cursorStep(), 3);
  view.setCursorStep(-1);
  EXPECT_EQ(view.cursorStep(), -1);
  EXPECT_FALSE(near(pixelAt(view.grab().toImage(), seen[3] + QPointF(2, 2)), kMapCursorColour, 3));
  // Collision cross (after step 1: at step 2's pose), in red.
  const QImage image = view.grab().toImage();
  EXPECT_GT(countColour(image, kMapCollisionColour), 0);
  view.clearRun();
  EXPECT_EQ(countColour(view.grab().toImage(), kMapCollisionColour), 0);
}

TEST_F(MapViewTest, VisibleSnapshotsFilterTheDots) {
  MapView view;
  view.setDataset(room_);
  const QSize size(800, 1000);
  const int all = countColour(view.renderImage(size), kMapSnapshotColour);
  EXPECT_EQ(view.drawnSnapshotCount(), 170);
  ASSERT_GT(all, 170 * 10);  // a few pixels per dot
  std::vector<bool> half(room_->snapshots.size());
  for (size_t k = 0; k < half.size(); ++k) half[k] = k % 2 == 0;
  view.setVisibleSnapshots(half);
  EXPECT_EQ(view.drawnSnapshotCount(), 85);
  const int some = countColour(view.renderImage(size), kMapSnapshotColour);
  EXPECT_GT(some, all * 4 / 10);
  EXPECT_LT(some, all * 6 / 10);
  view.setVisibleSnapshots(std::vector<bool>(room_->snapshots.size(), false));
  EXPECT_EQ(view.drawnSnapshotCount(), 0);
  EXPECT_EQ(countColour(view.renderImage(size), kMapSnapshotColour), 0);
  view.setVisibleSnapshots({});
  EXPECT_EQ(countColour(view.renderImage(size), kMapSnapshotColour), all);
}

TEST_F(MapViewTest, VectorsFromTheCurrentSnapshot) {
  MapView view;
  view.resize(600, 800);
  view.setDataset(room_);
  const int cur = indexOf("g_2_3");
  view.setCurrent(cur);
  const QColor method(31, 119, 180);
  view.setVectors({MapVector{"alv", 0.0, method, false}, MapVector{"truth", kPi / 2, QColor(0, 0, 0), true}});
  const QImage image = view.grab().toImage();
  const QPointF c = screenOf(view.transform(), cur);
  // "alv" points along +x (right on the screen); nothing of its colour straight up.
  EXPECT_TRUE(near(pixelAt(image, c + QPointF(25, 0)), method, 3));
  EXPECT_FALSE(near(pixelAt(image, c + QPointF(0, -25)), method, 60));
  view.setVectors({});
  EXPECT_FALSE(near(pixelAt(view.grab().toImage(), c + QPointF(25, 0)), method, 60));
}

TEST_F(MapViewTest, WheelZoomsAroundTheMouseAndDoubleClickResets) {
  MapView view;
  view.resize(600, 800);
  view.setDataset(room_);
  view.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&view));
  const MapTransform fitted = view.transform();
  const QPointF mouse(200, 300);
  const Eigen::Vector2d under = fitted.toWorld(mouse);
  QWheelEvent wheel(mouse, view.mapToGlobal(mouse), QPoint(), QPoint(0, 240), Qt::NoButton, Qt::NoModifier,
                    Qt::NoScrollPhase, false);
  QApplication::sendEvent(&view, &wheel);
  EXPECT_FALSE(view.fitsWindow());
  EXPECT_NEAR(view.transform().scale, 2.0 * fitted.scale, 1e-9);
  const QPointF back = view.transform().toScreen(under);
  EXPECT_NEAR(back.x(), mouse.x(), 1e-6);
  EXPECT_NEAR(back.y(), mouse.y(), 1e-6);
  // Drag pans by the mouse movement.
  const QPointF before = view.transform().toScreen(Eigen::Vector2d(0, 0));
  QTest::mousePress(&view, Qt::LeftButton, Qt::NoModifier, QPoint(100, 100));
  QTest::mouseMove(&view, QPoint(130, 110));
  QTest::mouseRelease(&view, Qt::LeftButton, Qt::NoModifier, QPoint(130, 110));
  const QPointF after = view.transform().toScreen(Eigen::Vector2d(0, 0));
  EXPECT_NEAR(after.x() - before.x(), 30, 1e-6);
  EXPECT_NEAR(after.y() - before.y(), 10, 1e-6);
  QTest::mouseDClick(&view, Qt::LeftButton, Qt::NoModifier, QPoint(5, 5));
  EXPECT_TRUE(view.fitsWindow());
  EXPECT_NEAR(view.transform().scale, fitted.scale, 1e-9);
}

void drawSquare(QPainter& p, const QRectF& r) { p.fillRect(r.adjusted(10, 10, -10, -10), QColor(200, 0, 0)); }

TEST(ViewExport, WritesPngSvgPdf) {
  test::TempDir tmp;
  const QString dir = QString::fromStdString(tmp.path().string());
  QString error;
  ASSERT_TRUE(exportPainting(dir + "/a.png", {120, 80}, drawSquare, &error)) << error.toStdString();
  const QImage png(dir + "/a.png");
  ASSERT_FALSE(png.isNull());
  EXPECT_EQ(png.size(), QSize(120, 80));
  EXPECT_EQ(QColor(png.pixel(60, 40)), QColor(200, 0, 0));
  EXPECT_EQ(QColor(png.pixel(2, 2)), QColor(Qt::white));  // white background

  ASSERT_TRUE(exportPainting(dir + "/a.svg", {120, 80}, drawSquare, &error)) << error.toStdString();
  QFile svg(dir + "/a.svg");
  ASSERT_TRUE(svg.open(QIODevice::ReadOnly));
  const QByteArray svg_text = svg.readAll();
  EXPECT_TRUE(svg_text.contains("<svg"));
  EXPECT_TRUE(svg_text.contains("#c80000")) << "the square's fill";

  ASSERT_TRUE(exportPainting(dir + "/a.PDF", {120, 80}, drawSquare, &error)) << error.toStdString();
  QFile pdf(dir + "/a.PDF");
  ASSERT_TRUE(pdf.open(QIODevice::ReadOnly));
  const QByteArray pdf_bytes = pdf.readAll();
  EXPECT_TRUE(pdf_bytes.startsWith("%PDF"));
  EXPECT_GT(pdf_bytes.size(), 200);

  EXPECT_EQ(exportFileFilter(), "PNG image (*.png);;SVG drawing (*.svg);;PDF document (*.pdf)");
}

TEST(ViewExport, FailsNamingTheFile) {
  test::TempDir tmp;
  const QString dir = QString::fromStdString(tmp.path().string());
  QString error;
  const QString bmp = dir + "/a.bmp";
  EXPECT_FALSE(exportPainting(bmp, {50, 50}, drawSquare, &error));
  EXPECT_TRUE(error.contains(bmp)) << error.toStdString();
  EXPECT_TRUE(error.contains("bmp")) << error.toStdString();
  EXPECT_FALSE(QFile::exists(bmp));

  error.clear();
  const QString missing = dir + "/no-such-folder/a.png";
  EXPECT_FALSE(exportPainting(missing, {50, 50}, drawSquare, &error));
  EXPECT_TRUE(error.contains(missing)) << error.toStdString();
  EXPECT_FALSE(QFile::exists(missing));

  // A failed export leaves an existing file as it was.
  const QString keep = dir + "/keep.png";
  ASSERT_TRUE(exportPainting(keep, {50, 50}, drawSquare, &error));
  const QImage before(keep);
  EXPECT_FALSE(exportPainting(keep, {0, 0}, drawSquare, &error));
  EXPECT_TRUE(error.contains(keep)) << error.toStdString();
  EXPECT_EQ(QImage(keep), before);
}

TEST_F(MapViewTest, ExportToWritesTheMap) {
  test::TempDir tmp;
  const QString dir = QString::fromStdString(tmp.path().string());
  MapView view;
  view.resize(400, 300);
  view.setDataset(room_);
  view.setField(*rows_, "alv");
  QString error;
  ASSERT_TRUE(view.exportTo(dir + "/map.png", &error)) << error.toStdString();
  const QImage png(dir + "/map.png");
  ASSERT_FALSE(png.isNull());
  EXPECT_EQ(png.size(), QSize(800, 600));  // at least 800 x 600
  EXPECT_GT(countColour(png, kMapSnapshotColour), 0);
  view.resize(1000, 700);
  ASSERT_TRUE(view.exportTo(dir + "/big.png", &error)) << error.toStdString();
  EXPECT_EQ(QImage(dir + "/big.png").size(), QSize(1000, 700));

  ASSERT_TRUE(view.exportTo(dir + "/map.svg", &error)) << error.toStdString();
  QFile svg(dir + "/map.svg");
  ASSERT_TRUE(svg.open(QIODevice::ReadOnly));
  const QByteArray text = svg.readAll();
  EXPECT_TRUE(text.contains("<svg"));
  // The CLI's colour for a zero error appears only in the legend's gradient stops and
  // near-perfect arrows; the snapshot colour is there for sure.
  EXPECT_TRUE(text.contains(kMapSnapshotColour.name().toLatin1())) << "snapshot dots";

  ASSERT_TRUE(view.exportTo(dir + "/map.pdf", &error)) << error.toStdString();
  QFile pdf(dir + "/map.pdf");
  ASSERT_TRUE(pdf.open(QIODevice::ReadOnly));
  EXPECT_TRUE(pdf.readAll().startsWith("%PDF"));

  EXPECT_FALSE(view.exportTo(dir + "/map.txt", &error));
  EXPECT_TRUE(error.contains(dir + "/map.txt")) << error.toStdString();
  EXPECT_FALSE(view.exportTo(dir + "/none/map.png", &error));
  EXPECT_TRUE(error.contains(dir + "/none/map.png")) << error.toStdString();
}

}  // namespace
}  // namespace hl
