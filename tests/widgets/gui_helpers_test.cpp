// The main window's small helpers: recent datasets, drag and drop, command line.
#include <gtest/gtest.h>
#include <QDir>
#include <QMimeData>
#include <QSettings>
#include <QUrl>

#include "command_line.h"
#include "dataset_drop.h"
#include "recent_datasets.h"
#include "testing.h"

namespace hl::gui {
namespace {

QString q(const std::filesystem::path& p) { return QString::fromStdString(p.string()); }

struct RecentFixture : ::testing::Test {
  test::TempDir tmp;
  QSettings settings{q(tmp.path() / "settings.ini"), QSettings::IniFormat};
  QString dir(int k) {
    const auto p = tmp.path() / ("ds" + std::to_string(k));
    std::filesystem::create_directories(p);
    return q(p);
  }
};

TEST_F(RecentFixture, NewestFirstWithoutDuplicates) {
  RecentDatasets r(&settings);
  EXPECT_TRUE(r.paths().isEmpty());
  r.add(dir(1));
  r.add(dir(2));
  r.add(dir(1) + "/");  // the same folder, spelled differently
  EXPECT_EQ(r.paths(), (QStringList{dir(1), dir(2)}));
}

TEST_F(RecentFixture, KeepsAtMostEight) {
  RecentDatasets r(&settings);
  for (int k = 0; k < 11; ++k) r.add(dir(k));
  const QStringList p = r.paths();
  ASSERT_EQ(p.size(), RecentDatasets::kMaxEntries);
  EXPECT_EQ(p.front(), dir(10));
  EXPECT_EQ(p.back(), dir(3));
}

TEST_F(RecentFixture, MissingFoldersArePruned) {
  RecentDatasets r(&settings);
  r.add(dir(1));
  r.add(dir(2));
  r.add(dir(3));
  std::filesystem::remove_all(tmp.path() / "ds2");
  EXPECT_EQ(r.paths(), (QStringList{dir(3), dir(1)}));
  // The pruned list is written back, so other readers of the settings agree.
  EXPECT_EQ(settings.value(RecentDatasets::kSettingsKey).toStringList(), (QStringList{dir(3), dir(1)}));
  // And persists across instances.
  EXPECT_EQ(RecentDatasets(&settings).paths().size(), 2);
  r.remove(dir(3));
  EXPECT_EQ(r.paths(), QStringList{dir(1)});
  r.clear();
  EXPECT_TRUE(r.paths().isEmpty());
}

TEST_F(RecentFixture, PruneRule) {
  const QStringList in{dir(1), "", q(tmp.path() / "never-existed"), dir(2), dir(1), dir(3)};
  EXPECT_EQ(RecentDatasets::prune(in, 2), (QStringList{dir(1), dir(2)}));
}

TEST(DatasetDrop, FolderOrTheFolderOfAFile) {
  test::TempDir tmp;
  test::writeText(tmp.path() / "ds" / "dataset.yaml", "x");
  QMimeData folder;
  folder.setUrls({QUrl::fromLocalFile(q(tmp.path() / "ds"))});
  EXPECT_EQ(datasetDirFromMime(folder), q(tmp.path() / "ds"));
  QMimeData file;
  file.setUrls({QUrl::fromLocalFile(q(tmp.path() / "ds" / "dataset.yaml"))});
  EXPECT_EQ(datasetDirFromMime(file), q(tmp.path() / "ds"));
  QMimeData web;
  web.setUrls({QUrl("https://example.org/ds")});
  EXPECT_TRUE(datasetDirFromMime(web).isEmpty());
  QMimeData text;
  text.setText("/tmp");
  EXPECT_TRUE(datasetDirFromMime(text).isEmpty());
}

TEST(CommandLine, DatasetSelectAndScreenshot) {
  const CommandLine cl = parseCommandLine({"hominglab", "/data/lab", "--select", "s3", "--screenshot", "out.png"});
  EXPECT_TRUE(cl.error.isEmpty()) << cl.error.toStdString();
  EXPECT_EQ(cl.dataset, "/data/lab");
  EXPECT_EQ(cl.select, "s3");
  EXPECT_EQ(cl.screenshot, "out.png");
  EXPECT_FALSE(cl.help);
}

TEST(CommandLine, LoadOptionsReachLoadDataset) {
  const CommandLine cl = parseCommandLine({"hominglab", "pair", "--format", "stereo-pair", "--intrinsics",
                                           "718.856,718.856,607.1928,185.2157", "--baseline", "0.573"});
  ASSERT_TRUE(cl.error.isEmpty()) << cl.error.toStdString();
  EXPECT_EQ(cl.load.format, "stereo-pair");
  ASSERT_TRUE(cl.load.intrinsics.has_value());
  EXPECT_DOUBLE_EQ(cl.load.intrinsics->cx, 607.1928);
  EXPECT_DOUBLE_EQ(*cl.load.baseline_m, 0.573);
  EXPECT_FALSE(parseCommandLine({"hominglab", "d", "--baseline", "far"}).error.isEmpty());
  EXPECT_FALSE(parseCommandLine({"hominglab", "d", "--intrinsics", "1,2,3"}).error.isEmpty());
  EXPECT_FALSE(parseCommandLine({"hominglab", "d", "--format", "no-such-format"}).error.isEmpty());
}

TEST(CommandLine, NothingIsFine) {
  const CommandLine cl = parseCommandLine({"hominglab"});
  EXPECT_TRUE(cl.error.isEmpty());
  EXPECT_TRUE(cl.dataset.isEmpty());
}

TEST(CommandLine, Errors) {
  EXPECT_FALSE(parseCommandLine({"hominglab", "a", "b"}).error.isEmpty());
  EXPECT_FALSE(parseCommandLine({"hominglab", "--bogus"}).error.isEmpty());
  EXPECT_FALSE(parseCommandLine({"hominglab", "--select", "s1"}).error.isEmpty());
  EXPECT_FALSE(parseCommandLine({"hominglab", "a", "--screenshot"}).error.isEmpty());
  EXPECT_TRUE(parseCommandLine({"hominglab", "--help"}).help);
}

}  // namespace
}  // namespace hl::gui
