#include "widgets/correspondence_view.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>

#include <gtest/gtest.h>
#include <QApplication>
#include <QGraphicsView>
#include <QSignalSpy>
#include <QTest>
#include <QToolButton>
#include <QWheelEvent>

#include "dataset/load.h"
#include "homing/comparison.h"
#include "pipeline/pair_matching.h"
#include "testing.h"

namespace hl {
namespace {

// One real pair of the bundled lab-stereo dataset (home and the cell one metre behind it),
// matched once for the whole program, with the flags of methods that between them use
// every category: HSV uses all, RHSV filters near features, Goedeme's EKF rejects outliers,
// lacks depth for some and leaves some kept.
struct LabPair {
  std::shared_ptr<const PairMatches> pair;
  std::vector<MethodResult> rows;  // "hsv", "rhsv", "goedeme-ekf"
};

const Snapshot& snapshotById(const Dataset& ds, const std::string& id) {
  for (const Snapshot& s : ds.snapshots)
    if (s.id == id) return s;
  throw std::runtime_error("lab-stereo has no snapshot " + id);
}

const LabPair& labPair() {
  static const LabPair lab = [] {
    const Dataset ds = loadDataset(test::sourceRoot() / "datasets" / "lab-stereo");
    const Snapshot& home = snapshotById(ds, "home");
    const Snapshot& current = snapshotById(ds, "g_1_0");
    LabPair l;
    auto pair = std::make_shared<PairMatches>(matchSnapshots(ds, home, current, FeatureOptions{}, nullptr));
    // RHSV's near filter at the median feature range drops about half of the features.
    std::vector<double> ranges;
    for (const Correspondence& c : pair->correspondences)
      if (c.current.point) ranges.push_back(c.current.point->norm());
    if (ranges.empty()) throw std::runtime_error("lab-stereo pair without 3D points");
    std::nth_element(ranges.begin(), ranges.begin() + static_cast<std::ptrdiff_t>(ranges.size() / 2), ranges.end());
    HomingOptions o;
    o.rhsv.near_start = ranges[ranges.size() / 2];
    l.rows = runMethods(homingInput(*pair, home, current, ds), {"hsv", "rhsv", "goedeme-ekf"}, o,
                        homingTruth(*current.ground_truth, *home.ground_truth));
    l.pair = std::move(pair);
    return l;
  }();
  return lab;
}

// Per-category counts straight from the flag bits, with the documented precedence.
std::array<int, kMatchCategoryCount> countsFromFlags(const std::vector<MatchFlags>& flags) {
  std::array<int, kMatchCategoryCount> n{};
  for (const MatchFlags& f : flags) {
    MatchCategory c = MatchCategory::Kept;
    if (f.has(MatchFlag::Outlier))
      c = MatchCategory::Outlier;
    else if (f.has(MatchFlag::FilteredNear))
      c = MatchCategory::FilteredNear;
    else if (f.has(MatchFlag::NoDepth))
      c = MatchCategory::NoDepth;
    else if (f.has(MatchFlag::Used))
      c = MatchCategory::Used;
    ++n[static_cast<std::size_t>(c)];
  }
  return n;
}

// A shown view of the lab pair, fitted into a fixed window.
class ShownView : public ::testing::Test {
 protected:
  void SetUp() override {
    view.resize(900, 500);
    view.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&view));
    view.setPair(labPair().pair);
    ASSERT_GT(view.lineCount(), 10);
  }
  QPoint screenPos(int k, bool home) const { return view.graphicsView()->mapFromScene(*view.featureScenePos(k, home)); }
  // Screen distance from `p` to the nearest feature other than match `except`'s.
  double clearance(QPoint p, int except) const {
    double best = 1e9;
    for (int k = 0; k < static_cast<int>(labPair().pair->correspondences.size()); ++k)
      for (const bool h : {true, false})
        if (k != except) best = std::min(best, std::hypot(screenPos(k, h).x() - p.x(), screenPos(k, h).y() - p.y()));
    return best;
  }
  // The home feature farthest from every other feature, so that hover and click are unambiguous.
  int isolatedMatch() const {
    int best = -1;
    double best_d = 0;
    for (int k = 0; k < static_cast<int>(labPair().pair->correspondences.size()); ++k) {
      const double d = clearance(screenPos(k, true), k);
      if (d > best_d) {
        best_d = d;
        best = k;
      }
    }
    EXPECT_GT(best_d, 12.0) << "no isolated feature to point at";
    return best;
  }
  QWidget* viewport() const { return view.graphicsView()->viewport(); }

  CorrespondenceView view;
};

TEST(MatchCategory, PrecedenceNamesAndColours) {
  MatchFlags f;
  EXPECT_EQ(matchCategory(f), MatchCategory::Kept);
  f.set(MatchFlag::Used);
  EXPECT_EQ(matchCategory(f), MatchCategory::Used);
  f.set(MatchFlag::NoDepth);
  EXPECT_EQ(matchCategory(f), MatchCategory::NoDepth);
  f.set(MatchFlag::FilteredNear);
  EXPECT_EQ(matchCategory(f), MatchCategory::FilteredNear);
  f.set(MatchFlag::Outlier);
  EXPECT_EQ(matchCategory(f), MatchCategory::Outlier);
  EXPECT_EQ(categoryName(MatchCategory::FilteredNear), "filtered (near)");
  EXPECT_EQ(categoryName(MatchCategory::NoDepth), "no depth");
  for (int i = 0; i < kMatchCategoryCount; ++i)
    for (int j = i + 1; j < kMatchCategoryCount; ++j)
      EXPECT_NE(categoryColour(categoryAt(i)), categoryColour(categoryAt(j))) << i << " " << j;
}

TEST(MatchCategory, DescribesWhatTheObservationHas) {
  FeatureObservation o;
  o.pixel = {412.0, 88.5};
  EXPECT_EQ(describeObservation(o), "u 412.0, v 88.5");
  o.bearing = 10.5 * M_PI / 180.0;
  o.elevation = -3.0 * M_PI / 180.0;
  o.point = Eigen::Vector3d(3.1, 0.4, 1.2);
  EXPECT_EQ(describeObservation(o, 1.234),
            "u 412.0, v 88.5 \u00b7 bearing 10.5\u00b0 \u00b7 elevation -3.0\u00b0 \u00b7 depth 1.23 m \u00b7 "
            "point (3.10, 0.40, 1.20) m");
  o.elevation = std::nan("");  // not finite: left out, never "nan"
  EXPECT_FALSE(describeObservation(o).contains("elevation"));
}

TEST(CorrespondenceView, OneLinePerCorrespondence) {
  const auto& lab = labPair();
  CorrespondenceView v;
  EXPECT_EQ(v.lineCount(), 0);
  v.setPair(lab.pair);
  ASSERT_FALSE(lab.pair->correspondences.empty());
  EXPECT_EQ(v.lineCount(), static_cast<int>(lab.pair->correspondences.size()));
  EXPECT_EQ(v.lineCount(MatchCategory::Kept), v.lineCount());  // no method yet
  // The scene holds both images: home above, current below, no overlap.
  ASSERT_TRUE(v.featureScenePos(0, true) && v.featureScenePos(0, false));
  EXPECT_LT(v.featureScenePos(0, true)->y(), lab.pair->home_view.image.rows);
  EXPECT_GT(v.featureScenePos(0, false)->y(), lab.pair->home_view.image.rows);
  EXPECT_FALSE(v.featureScenePos(static_cast<int>(lab.pair->correspondences.size()), true));
  const QImage img = v.renderImage();
  EXPECT_EQ(img.width(), lab.pair->home_view.image.cols);
  EXPECT_GT(img.height(), lab.pair->home_view.image.rows + lab.pair->current_view.image.rows);

  v.setPair(nullptr);
  EXPECT_EQ(v.lineCount(), 0);
  EXPECT_EQ(v.pair(), nullptr);
  v.setPair(lab.pair);
  v.showMessage("Matching\u2026");
  EXPECT_EQ(v.lineCount(), 0);
  EXPECT_EQ(v.pair(), nullptr);
}

TEST(CorrespondenceView, FlagsColourAndCategoriesToggle) {
  const auto& lab = labPair();
  CorrespondenceView v;
  v.setPair(lab.pair);
  std::array<bool, kMatchCategoryCount> seen{};
  for (const MethodResult& r : lab.rows) {
    SCOPED_TRACE(r.method);
    ASSERT_EQ(r.vector.flags.size(), lab.pair->correspondences.size());
    v.setFlags(r.vector.flags, QString::fromStdString(r.method));
    const auto expected = countsFromFlags(r.vector.flags);
    int total = 0;
    for (int i = 0; i < kMatchCategoryCount; ++i) {
      EXPECT_EQ(v.lineCount(categoryAt(i)), expected[static_cast<std::size_t>(i)])
          << categoryName(categoryAt(i)).toStdString();
      total += v.lineCount(categoryAt(i));
      seen[static_cast<std::size_t>(i)] =
          seen[static_cast<std::size_t>(i)] || expected[static_cast<std::size_t>(i)] > 0;
    }
    EXPECT_EQ(total, v.lineCount());
    // Hiding a category removes exactly its lines; showing it brings them back.
    for (int i = 0; i < kMatchCategoryCount; ++i) {
      const MatchCategory c = categoryAt(i);
      const int before = v.lineCount();
      v.setCategoryVisible(c, false);
      EXPECT_FALSE(v.categoryVisible(c));
      EXPECT_EQ(v.lineCount(), before - expected[static_cast<std::size_t>(i)]);
      EXPECT_EQ(v.lineCount(c), expected[static_cast<std::size_t>(i)]);  // counted even when hidden
      v.setCategoryVisible(c, true);
      EXPECT_EQ(v.lineCount(), before);
    }
  }
  for (int i = 0; i < kMatchCategoryCount; ++i)
    EXPECT_TRUE(seen[static_cast<std::size_t>(i)]) << "no method flagged " << categoryName(categoryAt(i)).toStdString();

  // The legend buttons switch categories too, and show the counts.
  v.setFlags(lab.rows[0].vector.flags, "hsv");
  const int used = v.lineCount(MatchCategory::Used);
  ASSERT_GT(used, 0);
  QToolButton* used_button = nullptr;
  for (QToolButton* b : v.findChildren<QToolButton*>())
    if (b->text().startsWith("used ")) used_button = b;
  ASSERT_NE(used_button, nullptr);
  EXPECT_EQ(used_button->text(), QString("used %1").arg(used));
  used_button->click();
  EXPECT_FALSE(v.categoryVisible(MatchCategory::Used));
  EXPECT_EQ(v.lineCount(), static_cast<int>(lab.pair->correspondences.size()) - used);
  used_button->click();
  EXPECT_TRUE(v.categoryVisible(MatchCategory::Used));

  // Flags of another pair (wrong size) colour nothing.
  v.setFlags(std::vector<MatchFlags>(lab.pair->correspondences.size() + 1, MatchFlags{1}), "hsv");
  EXPECT_EQ(v.lineCount(MatchCategory::Kept), static_cast<int>(lab.pair->correspondences.size()));
  EXPECT_EQ(v.lineCount(MatchCategory::Used), 0);
  v.setFlags(lab.rows[0].vector.flags, "hsv");
  v.clearFlags();
  EXPECT_EQ(v.lineCount(MatchCategory::Kept), static_cast<int>(lab.pair->correspondences.size()));
}

TEST(CorrespondenceView, ThousandsOfLinesWithoutAnItemEach) {
  // 20 copies of the lab matches, each shifted by a few pixels: thousands of lines, still a
  // fixed handful of scene items, and hit testing still finds the nearest feature.
  const auto& lab = labPair();
  auto many = std::make_shared<PairMatches>(*lab.pair);
  many->correspondences.clear();
  for (int copy = 0; copy < 20; ++copy)
    for (Correspondence c : lab.pair->correspondences) {
      c.home.pixel.x = std::clamp(c.home.pixel.x + 3.0 * copy, 0.0, lab.pair->home_view.image.cols - 1.0);
      c.current.pixel.y = std::clamp(c.current.pixel.y + 2.0 * copy, 0.0, lab.pair->current_view.image.rows - 1.0);
      many->correspondences.push_back(c);
    }
  const int n = static_cast<int>(many->correspondences.size());
  ASSERT_GT(n, 5000);
  CorrespondenceView v;
  v.resize(900, 500);
  v.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&v));
  const auto items_before = v.graphicsView()->scene()->items().size();
  v.setPair(many);
  v.graphicsView()->viewport()->repaint();  // paints every line once
  EXPECT_EQ(v.lineCount(), n);
  EXPECT_EQ(v.graphicsView()->scene()->items().size(), items_before);
  const QImage img = v.renderImage();
  EXPECT_FALSE(img.isNull());
  const int k = n - 1;
  const QPoint at = v.graphicsView()->mapFromScene(*v.featureScenePos(k, false));
  QTest::mouseMove(v.graphicsView()->viewport(), at);
  const Correspondence& m = many->correspondences[static_cast<std::size_t>(k)];
  EXPECT_TRUE(
      v.hoverText().contains(QString("u %1, v %2").arg(m.current.pixel.x, 0, 'f', 1).arg(m.current.pixel.y, 0, 'f', 1)))
      << v.hoverText().toStdString();
}

TEST_F(ShownView, HoverDescribesTheFeatureUnderTheMouse) {
  const int k = isolatedMatch();
  ASSERT_GE(k, 0);
  QSignalSpy hovered(&view, &CorrespondenceView::featureHovered);
  const Correspondence& m = labPair().pair->correspondences[static_cast<std::size_t>(k)];
  QTest::mouseMove(viewport(), screenPos(k, true) + QPoint(2, -2));  // within the hit radius
  const QString home_px = QString("u %1, v %2").arg(m.home.pixel.x, 0, 'f', 1).arg(m.home.pixel.y, 0, 'f', 1);
  const QString current_px = QString("u %1, v %2").arg(m.current.pixel.x, 0, 'f', 1).arg(m.current.pixel.y, 0, 'f', 1);
  EXPECT_TRUE(view.hoverText().contains(home_px)) << view.hoverText().toStdString();
  EXPECT_TRUE(view.hoverText().contains(current_px)) << view.hoverText().toStdString();
  EXPECT_TRUE(view.hoverText().contains("descriptor distance")) << view.hoverText().toStdString();
  EXPECT_TRUE(view.hoverText().contains("depth")) << "lab-stereo has depth: " << view.hoverText().toStdString();
  ASSERT_EQ(hovered.count(), 1);
  EXPECT_EQ(hovered.at(0).at(0).toString(), view.hoverText());

  // Away from every feature: nothing described.
  const QPoint corner(3, 3);
  ASSERT_GT(clearance(corner, -1), 6.0);
  QTest::mouseMove(viewport(), corner);
  EXPECT_EQ(view.hoverText(), "");
  EXPECT_EQ(hovered.count(), 2);
}

TEST_F(ShownView, ClickSelectsAndSelectMatchRoundTrips) {
  const int k = isolatedMatch();
  ASSERT_GE(k, 0);
  QSignalSpy selected(&view, &CorrespondenceView::matchSelected);
  QTest::mouseClick(viewport(), Qt::LeftButton, {}, screenPos(k, false));  // its current-view end
  ASSERT_EQ(selected.count(), 1);
  EXPECT_EQ(selected.at(0).at(0).toInt(), k);
  EXPECT_EQ(view.selectedMatch(), k);

  const QPoint corner(3, 3);
  ASSERT_GT(clearance(corner, -1), 6.0);
  QTest::mouseClick(viewport(), Qt::LeftButton, {}, corner);
  ASSERT_EQ(selected.count(), 2);
  EXPECT_EQ(selected.at(1).at(0).toInt(), -1);
  EXPECT_EQ(view.selectedMatch(), -1);

  const int last = static_cast<int>(labPair().pair->correspondences.size()) - 1;
  view.selectMatch(last);
  EXPECT_EQ(view.selectedMatch(), last);
  view.selectMatch(last + 1);  // out of range clears
  EXPECT_EQ(view.selectedMatch(), -1);
  view.selectMatch(0);
  view.selectMatch(-1);
  EXPECT_EQ(view.selectedMatch(), -1);
  EXPECT_EQ(selected.count(), 2);  // selectMatch never emits
}

void wheel(QWidget* viewport, QPoint at, int notches) {
  QWheelEvent e(QPointF(at), QPointF(viewport->mapToGlobal(at)), {}, QPoint(0, 120 * notches), Qt::NoButton,
                Qt::NoModifier, Qt::NoScrollPhase, false);
  QApplication::sendEvent(viewport, &e);
}

TEST_F(ShownView, WheelZoomsAroundTheMouseAndDoubleClickFits) {
  QGraphicsView* gv = view.graphicsView();
  const double fitted = gv->transform().m11();
  EXPECT_TRUE(view.fitsWindow());
  const QPoint centre = viewport()->rect().center();
  wheel(viewport(), centre, 3);
  EXPECT_NEAR(gv->transform().m11(), fitted * std::pow(1.25, 3), 1e-9);
  EXPECT_FALSE(view.fitsWindow());
  // Once the scene overflows the window, the point under the mouse stays under it.
  const QPoint at = centre + QPoint(120, 60);
  const QPointF scene_at = gv->mapToScene(at);
  wheel(viewport(), at, 2);
  EXPECT_NEAR(gv->transform().m11(), fitted * std::pow(1.25, 5), 1e-9);
  const QPointF still = gv->mapToScene(at);
  const double tolerance = 1.5 / gv->transform().m11();  // rounding to whole screen pixels
  EXPECT_NEAR(still.x(), scene_at.x(), tolerance);
  EXPECT_NEAR(still.y(), scene_at.y(), tolerance);
  QTest::mouseDClick(viewport(), Qt::LeftButton, {}, QPoint(3, 3));
  EXPECT_TRUE(view.fitsWindow());
  EXPECT_NEAR(gv->transform().m11(), fitted, 1e-9);
}

}  // namespace
}  // namespace hl
