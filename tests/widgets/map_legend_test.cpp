// The map's legend (widgets/map_legend.h): it names every symbol the scene draws, sits where
// it hides no data (the map is fitted and clipped beside it, on screen and in exports), and its
// check boxes show and hide the pair vectors, the field and the playback.
#include "widgets/map_legend.h"

#include <gtest/gtest.h>

#include <algorithm>

#include <QTest>

#include "dataset/load.h"
#include "testing.h"
#include "widgets/map_view.h"

namespace hl {
namespace {

const QColor kProbe{255, 0, 255};  // a vector colour nothing else uses

std::shared_ptr<const Dataset> room() {
  static const auto ds = std::make_shared<const Dataset>(loadDataset(test::sourceRoot() / "datasets/room-panorama"));
  return ds;
}

int indexOf(const Dataset& ds, const std::string& id) {
  for (size_t k = 0; k < ds.snapshots.size(); ++k)
    if (ds.snapshots[k].id == id) return static_cast<int>(k);
  return -1;
}

std::vector<FieldRow> someField(const Dataset& ds) {
  std::vector<FieldRow> rows;
  for (int k = 0; k < 6; ++k) {
    FieldRow r;
    const Pose& g = *ds.snapshots[static_cast<size_t>(k)].ground_truth;
    r.position = {g.x, g.y};
    if (k != 3) {  // cell 3 failed
      r.direction = 0.5;
      r.error = 0.2 * k;
    }
    rows.push_back(r);
  }
  return rows;
}

std::shared_ptr<PlaybackRun> someRun() {
  auto run = std::make_shared<PlaybackRun>();
  run->home = Pose{.x = 0.0, .y = 0.0};
  run->start = Pose{.x = 1.0, .y = -1.5};
  for (int k = 0; k < 3; ++k) {
    PlaybackStep s;
    s.pose = Pose{.x = 1.0 - 0.4 * k, .y = -1.5 + 0.5 * k, .heading = 2.0};
    s.vector.direction = 0.1;
    SonarRanges sonar;
    sonar.fill(4.0);
    sonar[1] = 0.7;
    s.sonar = sonar;
    s.travel = -0.3;
    s.collided = k == 1;
    run->steps.push_back(s);
    run->path.push_back(s.pose);
  }
  run->final_pose = run->steps.back().pose;
  return run;
}

int countIn(const QImage& image, const QRectF& r, QColor c) {
  int n = 0;
  for (int y = std::max(0, static_cast<int>(r.top())); y < std::min(image.height(), static_cast<int>(r.bottom())); ++y)
    for (int x = std::max(0, static_cast<int>(r.left())); x < std::min(image.width(), static_cast<int>(r.right())); ++x)
      n += QColor(image.pixel(x, y)) == c ? 1 : 0;
  return n;
}

// Pixels of `r` that differ between two renders of the same size.
int differingIn(const QImage& a, const QImage& b, const QRectF& r) {
  int n = 0;
  for (int y = std::max(0, static_cast<int>(r.top())); y < std::min(a.height(), static_cast<int>(r.bottom())); ++y)
    for (int x = std::max(0, static_cast<int>(r.left())); x < std::min(a.width(), static_cast<int>(r.right())); ++x)
      n += a.pixel(x, y) == b.pixel(x, y) ? 0 : 1;
  return n;
}

// The centre of the legend row naming `label` (rows scanned in 1 px steps; the check box rows only).
std::optional<QPointF> toggleOf(const MapView& view, MapLayer layer) {
  const QRectF legend = view.layout().legend;
  for (double y = legend.top(); y < legend.bottom(); y += 1.0) {
    const QPointF p(legend.left() + 8, y);
    if (mapLegendToggleAt(view.scene(), legend, p, QFontMetricsF(view.font())) == layer) return p;
  }
  return std::nullopt;
}

struct LegendTest : ::testing::Test {
  MapView view;
  void SetUp() override {
    view.resize(900, 600);
    view.setDataset(room());
    view.setHome(indexOf(*room(), "g_4_8"));
    view.setCurrent(indexOf(*room(), "g_9_8"));  // the right edge of the grid
    view.setVectors({{"probe", 0.0, kProbe, false}, {"truth", 2.0, Qt::black, true}});
  }
};

TEST_F(LegendTest, NamesEverySymbolTheSceneDraws) {
  auto has = [&](const QString& label) {
    const auto labels = mapLegendLabels(view.scene());
    return std::find(labels.begin(), labels.end(), label) != labels.end();
  };
  for (const char* l : {"Dataset", "snapshot", "home", "current view", "Pair vectors", "probe", "truth"})
    EXPECT_TRUE(has(l)) << l;
  EXPECT_FALSE(has("Playback"));
  EXPECT_FALSE(has("angular error, deg"));
  view.setField(someField(*room()), "alv, home g_4_8");
  for (const char* l : {"Field", "alv, home g_4_8", "angular error, deg", "failed cell"}) EXPECT_TRUE(has(l)) << l;
  view.setRun(someRun(), {MapSegment{{-1, -3}, {2, -3}}}, SonarConfig::pioneer3at());
  for (const char* l : {"Playback", "walls, obstacles", "path, dots: views", "start", "collision"})
    EXPECT_TRUE(has(l)) << l;
  EXPECT_FALSE(has("robot at the step"));  // no cursor yet
  view.setCursorStep(1);
  for (const char* l :
       {"robot at the step", "homing vector", "sonar echo", "sonar histogram", "free valley", "travel heading"})
    EXPECT_TRUE(has(l)) << l;
  // The legend is drawn: its column has dark (text) pixels.
  const QImage image = view.grab().toImage();
  EXPECT_GT(countIn(image, view.layout().legend, Qt::black), 100);
}

TEST_F(LegendTest, HidesNoDataAndClipsVectorsToTheMap) {
  const MapLayout l = view.layout();
  ASSERT_FALSE(l.legend.isEmpty());
  EXPECT_FALSE(l.data.intersects(l.legend));
  EXPECT_EQ(l.data.united(l.legend), QRectF(view.rect()));
  // Every snapshot is fitted into the data part.
  const MapTransform t = view.transform();
  for (const Snapshot& s : room()->snapshots)
    EXPECT_TRUE(l.data.contains(t.toScreen(Eigen::Vector2d(s.ground_truth->x, s.ground_truth->y)))) << s.id;
  // The probe vector points right from the grid's right edge, at the legend: drawn up to it, not over it.
  const QImage image = view.grab().toImage();
  EXPECT_GT(countIn(image, l.data, kProbe), 20);
  const QRectF legend_without_its_symbol = l.legend.adjusted(40, 0, 0, 0);
  EXPECT_EQ(countIn(image, legend_without_its_symbol, kProbe), 0);
  // Exports draw the same legend.
  test::TempDir tmp;
  QString error;
  ASSERT_TRUE(view.exportTo(QString::fromStdString((tmp.path() / "map.svg").string()), &error)) << error.toStdString();
  const std::string svg = test::readText(tmp.path() / "map.svg");
  EXPECT_NE(svg.find("Pair vectors"), std::string::npos);
  EXPECT_NE(svg.find("current view"), std::string::npos);
}

TEST_F(LegendTest, CheckBoxesShowAndHideEachLayer) {
  view.setField(someField(*room()), "alv");
  view.setRun(someRun(), {}, SonarConfig::pioneer3at());
  view.setCursorStep(0);
  view.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&view));
  for (const MapLayer layer : {MapLayer::Vectors, MapLayer::Field, MapLayer::Run}) {
    SCOPED_TRACE(static_cast<int>(layer));
    const QRectF data = view.layout().data;
    const QImage shown = view.grab().toImage();
    if (layer == MapLayer::Vectors) {
      EXPECT_GT(countIn(shown, data, kProbe), 20);
    }
    if (layer == MapLayer::Run) {
      EXPECT_GT(countIn(shown, data, kMapCollisionColour), 0);
    }
    const auto at = toggleOf(view, layer);
    ASSERT_TRUE(at);
    EXPECT_TRUE(view.layerShown(layer));
    QTest::mouseClick(&view, Qt::LeftButton, {}, at->toPoint());
    EXPECT_FALSE(view.layerShown(layer));
    const QImage hidden = view.grab().toImage();
    EXPECT_GT(differingIn(shown, hidden, data), 50) << "hiding a layer takes it off the map";
    if (layer == MapLayer::Vectors) {
      EXPECT_EQ(countIn(hidden, data, kProbe), 0);
    }
    if (layer == MapLayer::Run) {
      EXPECT_EQ(countIn(hidden, data, kMapCollisionColour), 0);
    }
    const auto again = toggleOf(view, layer);  // the rows below a hidden layer moved up
    ASSERT_TRUE(again);
    QTest::mouseClick(&view, Qt::LeftButton, {}, again->toPoint());
    EXPECT_TRUE(view.layerShown(layer));
    EXPECT_EQ(differingIn(shown, view.grab().toImage(), data), 0) << "shown again, the same map";
  }
  EXPECT_GT(view.fieldArrowCount(), 0);
  EXPECT_GT(countIn(view.grab().toImage(), view.layout().data, kProbe), 20);
  // A new field is shown even when the last one was hidden.
  view.setLayerShown(MapLayer::Field, false);
  view.setField(someField(*room()), "again");
  EXPECT_TRUE(view.layerShown(MapLayer::Field));
}

TEST_F(LegendTest, RowsThatDoNotFitAreLeftOutNotOverlapped) {
  view.setField(someField(*room()), "alv");
  view.setRun(someRun(), {}, SonarConfig::pioneer3at());
  view.setCursorStep(0);
  EXPECT_TRUE(toggleOf(view, MapLayer::Run));
  view.resize(900, 260);  // the pair vectors fit, the playback's rows do not
  EXPECT_TRUE(toggleOf(view, MapLayer::Vectors));
  EXPECT_FALSE(toggleOf(view, MapLayer::Run)) << "a row not drawn cannot be clicked";
}

TEST(MapEmptyState, SaysWhyNothingIsDrawn) {
  MapView view;
  view.resize(600, 400);
  EXPECT_TRUE(mapEmptyText(view.scene()).startsWith("No dataset")) << mapEmptyText(view.scene()).toStdString();
  auto blind = std::make_shared<Dataset>(*room());
  for (Snapshot& s : blind->snapshots) s.ground_truth.reset();
  view.setDataset(blind);
  EXPECT_TRUE(mapEmptyText(view.scene()).contains("ground-truth position")) << mapEmptyText(view.scene()).toStdString();
  EXPECT_GT(countIn(view.grab().toImage(), view.layout().data, QColor(110, 110, 110)), 20) << "the words are drawn";
  view.setVisibleSnapshots(std::vector<bool>(room()->snapshots.size(), false));
  view.setDataset(room());
  EXPECT_EQ(mapEmptyText(view.scene()), "");
  view.setVisibleSnapshots(std::vector<bool>(room()->snapshots.size(), false));
  EXPECT_TRUE(mapEmptyText(view.scene()).startsWith("The set shown")) << mapEmptyText(view.scene()).toStdString();
}

}  // namespace
}  // namespace hl
