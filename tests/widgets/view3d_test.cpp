// The 3D view under a real (virtual) display: run through xvfb-run, not on the offscreen
// platform, because QOpenGLWidget gets no context there. That fallback is checked in a child
// process started on the offscreen platform (one process cannot have two Qt platforms).
#include "widgets/view3d.h"

#include <gtest/gtest.h>

#include <QApplication>
#include <QCheckBox>
#include <QLabel>
#include <QMouseEvent>
#include <QOpenGLWidget>
#include <QProcess>
#include <QPushButton>
#include <QTest>
#include <cstdlib>

#include "dataset/load.h"
#include "dataset/view_cloud.h"
#include "pipeline/pair_matching.h"
#include "testing.h"
#include "widgets/vtk_scene.h"

namespace {

constexpr const char* kChildFlag = "HL_VIEW3D_OFFSCREEN_CHILD";

class QtGlEnvironment : public ::testing::Environment {
 public:
  void SetUp() override {
    hl::View3D::setDefaultSurfaceFormat();  // before the QApplication, as main() does
    app_ = new QApplication(argc_, argv_);
  }
  void TearDown() override {
    delete app_;
    app_ = nullptr;
  }

 private:
  static inline int argc_ = 1;
  static inline char name_[] = "widgets_view3d_test";
  static inline char* argv_[] = {name_, nullptr};
  QApplication* app_ = nullptr;
};

[[maybe_unused]] ::testing::Environment* const kEnv = ::testing::AddGlobalTestEnvironment(new QtGlEnvironment);

}  // namespace

namespace hl {
namespace {

bool isChild() { return qEnvironmentVariableIsSet(kChildFlag); }

struct LabStereo {
  Dataset ds;
  Snapshot home, rolled, current;
  View home_view, rolled_view, current_view;
};

const LabStereo& lab() {
  static const LabStereo l = [] {
    LabStereo r;
    r.ds = loadDataset(test::sourceRoot() / "datasets" / "lab-stereo");
    r.home = *r.ds.find("home");
    r.rolled = *r.ds.find("home-rolled");
    r.current = *r.ds.find("g_2_1");
    r.home_view = loadViews(r.ds, r.home).at(0);
    r.rolled_view = loadViews(r.ds, r.rolled).at(0);
    r.current_view = loadViews(r.ds, r.current).at(0);
    return r;
  }();
  return l;
}

bool isBackground(QRgb c) {
  return std::abs(qRed(c) - kSceneBackground.r) <= 3 && std::abs(qGreen(c) - kSceneBackground.g) <= 3 &&
         std::abs(qBlue(c) - kSceneBackground.b) <= 3;
}

int foregroundPixels(const QImage& img) {
  int n = 0;
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x) n += isBackground(img.pixel(x, y)) ? 0 : 1;
  return n;
}

int differingPixels(const QImage& a, const QImage& b) {
  if (a.size() != b.size()) return a.width() * a.height();
  int n = 0;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x) n += a.pixel(x, y) == b.pixel(x, y) ? 0 : 1;
  return n;
}

// A shown 640x480 view; fails the test when the display gives no OpenGL.
class View3DTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(view_.hasOpenGL()) << "run under xvfb-run: " << view_.messageText().toStdString();
    view_.resize(640, 480);
    view_.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&view_));
  }
  QImage grab() {
    QImage img = view_.grabImage();
    EXPECT_FALSE(img.isNull());
    return img.convertToFormat(QImage::Format_RGB32);
  }
  int pixels(const QImage& img) const { return img.width() * img.height(); }
  View3D view_;
};

TEST(View3DDetection, OffscreenAndOldContextsAreRefused) {
  EXPECT_FALSE(openGLUsable("offscreen", std::make_pair(4, 5)));
  EXPECT_FALSE(openGLUsable("minimal", std::make_pair(4, 5)));
  EXPECT_FALSE(openGLUsable("xcb", std::nullopt));
  EXPECT_FALSE(openGLUsable("xcb", std::make_pair(3, 1)));
  EXPECT_FALSE(openGLUsable("xcb", std::make_pair(2, 1)));
  EXPECT_TRUE(openGLUsable("xcb", std::make_pair(3, 2)));
  EXPECT_TRUE(openGLUsable("xcb", std::make_pair(4, 5)));
}

TEST_F(View3DTest, RendersThePairsCloudsFromTheirDepth) {
  const LabStereo& l = lab();
  EXPECT_EQ(foregroundPixels(grab()), 0) << "an empty scene is all background";
  view_.setPair(l.home_view, l.home, l.current_view, l.current);
  // The scene holds the display clouds of both views (viewCloud at stride 2, 8 m).
  const size_t expected =
      viewCloud(l.home_view, CloudOptions{}).size() + viewCloud(l.current_view, CloudOptions{}).size();
  EXPECT_GT(view_.pointCount(), 10000);
  EXPECT_EQ(view_.pointCount(), static_cast<int>(expected));
  const QImage img = grab();
  EXPECT_EQ(img.size(), view_.findChild<QOpenGLWidget*>()->size() * view_.devicePixelRatio());
  const int fg = foregroundPixels(img);
  EXPECT_GT(fg, pixels(img) / 10) << "the clouds should cover a good part of the frame";
  EXPECT_LT(fg, pixels(img)) << "some background should remain";
  view_.clear();
  EXPECT_EQ(view_.pointCount(), 0);
  EXPECT_EQ(foregroundPixels(grab()), 0);
}

TEST_F(View3DTest, LevellingRotatesOnlyCloudsWithImuTilt) {
  const LabStereo& l = lab();
  ASSERT_TRUE(l.rolled.imu && std::abs(l.rolled.imu->roll) > 0.1);
  ASSERT_TRUE(l.current.imu && l.current.imu->roll == 0.0 && l.current.imu->pitch == 0.0);
  view_.setPair(l.current_view, l.current, l.home_view, l.home);  // both with zero IMU tilt
  const QImage flat_raw = grab();
  view_.setLevelled(true);
  EXPECT_TRUE(view_.findChild<QCheckBox*>()->isChecked());
  EXPECT_EQ(differingPixels(flat_raw, grab()), 0) << "zero tilt levels to the same cloud";
  view_.setLevelled(false);

  view_.setPair(l.rolled_view, l.rolled, l.home_view, l.home);  // home rolled by 20 degrees
  const QImage raw = grab();
  view_.findChild<QCheckBox*>()->click();  // the toolbar's checkbox
  EXPECT_TRUE(view_.levelled());
  const QImage levelled = grab();
  EXPECT_GT(differingPixels(raw, levelled), pixels(raw) / 50);
  view_.setLevelled(false);
  EXPECT_LT(differingPixels(raw, grab()), pixels(raw) / 1000) << "back to raw";
}

TEST_F(View3DTest, OneLinePerMatchWithPointsOnBothSides) {
  const LabStereo& l = lab();
  view_.setPair(l.home_view, l.home, l.current_view, l.current);
  std::vector<Correspondence> matches;
  int with_both = 0;
  for (int u = 20; u < l.home_view.image.cols; u += 60) {
    Correspondence m;
    m.home.pixel = {static_cast<double>(u), 70.0};
    m.home.point = l.home_view.point(m.home.pixel);
    m.current.pixel = {static_cast<double>(u), 70.0};
    m.current.point = l.current_view.point(m.current.pixel);
    with_both += (m.home.point && m.current.point) ? 1 : 0;
    matches.push_back(m);
  }
  Correspondence missing;  // only the home side has a point
  missing.home.point = Eigen::Vector3d(1.0, 0.0, 0.5);
  matches.push_back(missing);
  ASSERT_GE(with_both, 5);
  view_.setMatches(matches);
  EXPECT_EQ(view_.lineCount(), with_both);
  const QImage plain = grab();
  view_.selectMatch(0);
  EXPECT_GT(differingPixels(plain, grab()), 20) << "the selected line is highlighted";
  view_.selectMatch(static_cast<int>(matches.size()) - 1);  // has no line: nothing highlighted
  EXPECT_LT(differingPixels(plain, grab()), 5);
  view_.selectMatch(-1);
  view_.setMatches({});
  EXPECT_EQ(view_.lineCount(), 0);
}

// The real matches of the pair (core matching) join the clouds; the picture is the README's.
TEST_F(View3DTest, RealMatchesJoinTheClouds) {
  const LabStereo& l = lab();
  const PairMatches pair = matchViews(l.home_view, l.current_view, FeatureOptions{}, nullptr);
  int with_both = 0;
  for (const auto& c : pair.correspondences) with_both += (pointOf(c.home) && pointOf(c.current)) ? 1 : 0;
  ASSERT_GT(with_both, 20);
  view_.setPair(l.home_view, l.home, l.current_view, l.current);
  view_.setMatches(pair.correspondences);
  EXPECT_EQ(view_.lineCount(), with_both);
  const QImage shot = grab();
  EXPECT_GT(foregroundPixels(shot), pixels(shot) / 10);
  const QString dir = qEnvironmentVariable("HOMINGLAB_SCREENSHOT_DIR");
  if (!dir.isEmpty()) {
    std::filesystem::create_directories(dir.toStdString());
    EXPECT_TRUE(view_.exportImage().save(dir + "/view3d.png"));  // with its legend, as exported
  }
}

TEST_F(View3DTest, WithoutGroundTruthBothCloudsAreStillShown) {
  const LabStereo& l = lab();
  Snapshot a = l.home, b = l.current;
  a.ground_truth.reset();
  view_.setPair(l.home_view, a, l.current_view, b);
  EXPECT_EQ(view_.pointCount(), static_cast<int>(viewCloud(l.home_view, CloudOptions{}).size() +
                                                 viewCloud(l.current_view, CloudOptions{}).size()));
  EXPECT_GT(foregroundPixels(grab()), pixels(grab()) / 10);
}

TEST_F(View3DTest, TrajectoryAndRobotCursorAreDrawn) {
  const QImage empty = grab();
  std::vector<Pose> poses;
  for (int i = 0; i < 8; ++i) poses.push_back({.x = 0.3 * i, .y = 0.1 * i * i, .heading = 0.2 * i});
  view_.setTrajectory(poses);
  view_.resetCamera();
  const QImage with_path = grab();
  EXPECT_GT(foregroundPixels(with_path), 100);
  view_.setRobotPose(poses[3]);
  EXPECT_GT(differingPixels(with_path, grab()), 50) << "the cursor frame adds pixels";
  view_.setRobotPose(std::nullopt);
  EXPECT_EQ(differingPixels(with_path, grab()), 0);
}

TEST_F(View3DTest, DraggingOrbitsAndResetViewRestores) {
  const LabStereo& l = lab();
  view_.setPair(l.home_view, l.home, l.current_view, l.current);
  const QImage before = grab();
  auto* area = view_.findChild<QOpenGLWidget*>();
  ASSERT_NE(area, nullptr);
  const QPointF a(200, 200), b(320, 230);
  QMouseEvent press(QEvent::MouseButtonPress, a, area->mapToGlobal(a), Qt::LeftButton, Qt::LeftButton, Qt::NoModifier);
  QMouseEvent move(QEvent::MouseMove, b, area->mapToGlobal(b), Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
  QMouseEvent release(QEvent::MouseButtonRelease, b, area->mapToGlobal(b), Qt::LeftButton, Qt::NoButton,
                      Qt::NoModifier);
  QApplication::sendEvent(area, &press);
  QApplication::sendEvent(area, &move);
  QApplication::sendEvent(area, &release);
  const QImage orbited = grab();
  EXPECT_GT(differingPixels(before, orbited), pixels(before) / 20);
  QWheelEvent wheel(b, area->mapToGlobal(b), QPoint(), QPoint(0, 120), Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase,
                    false);
  QApplication::sendEvent(area, &wheel);
  EXPECT_GT(differingPixels(orbited, grab()), pixels(before) / 20) << "the wheel zooms";
  QPushButton* reset = nullptr;
  for (auto* button : view_.findChildren<QPushButton*>())
    if (button->text() == "Reset view") reset = button;
  ASSERT_NE(reset, nullptr);
  reset->click();
  EXPECT_LT(differingPixels(before, grab()), pixels(before) / 1000);
}

TEST_F(View3DTest, LegendNamesWhatIsDrawnAndGoesIntoTheExport) {
  const LabStereo& l = lab();
  view_.setPair(l.home_view, l.home, l.current_view, l.current);
  QCoreApplication::processEvents();
  for (const char* words : {"home cloud", "current cloud", "match", "selected match", "trajectory", "x", "y", "z"})
    EXPECT_TRUE(view_.legendText().contains(words)) << words << " in " << view_.legendText().toStdString();
  const QLabel* legend = view_.findChild<QLabel*>("legend");
  ASSERT_NE(legend, nullptr);
  EXPECT_TRUE(legend->isVisible());
  // Under the render area, not over it.
  const QWidget* area = view_.findChild<QOpenGLWidget*>();
  EXPECT_GE(legend->mapTo(&view_, QPoint(0, 0)).y(), area->mapTo(&view_, QPoint(0, area->height())).y());
  const QImage frame = grab(), exported = view_.exportImage();
  EXPECT_EQ(exported.width(), frame.width());
  EXPECT_EQ(exported.height(), frame.height() + legend->height() * view_.devicePixelRatio());
  EXPECT_EQ(exported.copy(0, 0, frame.width(), frame.height()).convertToFormat(QImage::Format_RGB32), frame);
}

TEST_F(View3DTest, AnEmptySceneSaysWhy) {
  EXPECT_TRUE(view_.emptyText().startsWith("Nothing to show in 3D yet")) << view_.emptyText().toStdString();
  const LabStereo& l = lab();
  View home = l.home_view, current = l.current_view;
  home.depth.release();
  current.depth.release();
  view_.setPair(home, l.home, current, l.current);
  EXPECT_EQ(view_.pointCount(), 0);
  EXPECT_TRUE(view_.emptyText().contains("No depth in home and g_2_1")) << view_.emptyText().toStdString();
  EXPECT_FALSE(view_.findChild<QLabel*>("legend")->isVisibleTo(&view_));
  // The message lies over the frame, not in it: the frame holds only the two views' axes (839 px here).
  EXPECT_LT(foregroundPixels(grab()), 2000);
  view_.setPair(l.home_view, l.home, l.current_view, l.current);
  EXPECT_EQ(view_.emptyText(), "");
  // A trajectory alone is something to show.
  view_.clear();
  EXPECT_FALSE(view_.emptyText().isEmpty());
  view_.setTrajectory({Pose{}, Pose{.x = 1.0}});
  EXPECT_EQ(view_.emptyText(), "");
}

// Runs in a child process on the offscreen platform (started by the test below).
TEST(View3DOffscreen, ShowsAMessageInsteadOfRendering) {
  if (!isChild()) {
    QProcess child;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("QT_QPA_PLATFORM", "offscreen");
    env.insert(kChildFlag, "1");
    child.setProcessEnvironment(env);
    child.start(QCoreApplication::applicationFilePath(), {"--gtest_filter=View3DOffscreen.*"});
    ASSERT_TRUE(child.waitForFinished(60000));
    const QString out = QString::fromLocal8Bit(child.readAllStandardOutput() + child.readAllStandardError());
    EXPECT_EQ(child.exitStatus(), QProcess::NormalExit) << out.toStdString();
    EXPECT_EQ(child.exitCode(), 0) << out.toStdString();
    EXPECT_TRUE(out.contains("[  PASSED  ] 1 test")) << out.toStdString();
    return;
  }
  ASSERT_EQ(QGuiApplication::platformName(), "offscreen");
  EXPECT_FALSE(probeOpenGL());
  View3D view;
  EXPECT_FALSE(view.hasOpenGL());
  EXPECT_TRUE(view.messageText().contains("offscreen")) << view.messageText().toStdString();
  view.resize(640, 480);
  view.show();
  const LabStereo& l = lab();
  view.setPair(l.home_view, l.home, l.current_view, l.current);  // still accepted, never crashes
  view.setLevelled(true);
  EXPECT_GT(view.pointCount(), 0);
  EXPECT_TRUE(view.grabImage().isNull());
}

}  // namespace
}  // namespace hl
