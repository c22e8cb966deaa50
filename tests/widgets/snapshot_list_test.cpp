#include "widgets/snapshot_list.h"

#include <gtest/gtest.h>
#include <QSignalSpy>
#include <QTableView>

#include "sample_dataset.h"
#include "widgets/display_format.h"
#include "widgets/snapshot_list_model.h"

namespace hl {
namespace {

std::shared_ptr<const Dataset> sample(int n) {
  auto ds = std::make_shared<Dataset>(test::sampleMeta());
  for (int k = 0; k < n; ++k) ds->snapshots.push_back(test::sampleSnapshot(k));
  ds->snapshots.back().set.clear();
  ds->snapshots.back().ground_truth.reset();
  return ds;
}

QString cell(const SnapshotListModel& m, int row, int col) { return m.data(m.index(row, col)).toString(); }

TEST(SnapshotListModel, RowsFollowTheDataset) {
  SnapshotListModel m;
  EXPECT_EQ(m.rowCount(), 0);
  m.setDataset(sample(4));
  ASSERT_EQ(m.rowCount(), 4);
  EXPECT_EQ(m.columnCount(), SnapshotListModel::ColumnCount);
  EXPECT_EQ(cell(m, 0, SnapshotListModel::Id), "s0");
  EXPECT_EQ(cell(m, 0, SnapshotListModel::Set), "home");
  EXPECT_EQ(cell(m, 2, SnapshotListModel::Set), "current");
  EXPECT_EQ(cell(m, 2, SnapshotListModel::X), "1.000");
  EXPECT_EQ(cell(m, 2, SnapshotListModel::Y), "2.000");
  EXPECT_EQ(cell(m, 2, SnapshotListModel::Heading), QString::fromUtf8("20.0°"));
  EXPECT_EQ(cell(m, 2, SnapshotListModel::Cell), "2, 4");
  EXPECT_EQ(cell(m, 3, SnapshotListModel::Set), absentText());
  EXPECT_EQ(cell(m, 3, SnapshotListModel::X), absentText());
  EXPECT_EQ(m.data(m.index(3, 0), SnapshotListModel::kSnapshotIndexRole).toInt(), 3);
  EXPECT_EQ(m.rowOf("s2"), 2);
  EXPECT_EQ(m.rowOf("nope"), -1);
  m.setDataset(nullptr);
  EXPECT_EQ(m.rowCount(), 0);
}

TEST(SnapshotList, SelectionReportsDatasetIndex) {
  SnapshotList list;
  list.setDataset(sample(5));
  QSignalSpy changed(&list, &SnapshotList::currentSnapshotChanged);
  EXPECT_TRUE(list.selectId("s3"));
  ASSERT_EQ(changed.count(), 1);
  EXPECT_EQ(changed.takeFirst().at(0).toInt(), 3);
  EXPECT_EQ(list.currentSnapshot(), 3);
  EXPECT_FALSE(list.selectId("missing"));
  EXPECT_EQ(list.currentSnapshot(), 3);
}

TEST(SnapshotList, FilterHidesRowsButNotTheIndexMapping) {
  SnapshotList list;
  list.setDataset(sample(5));
  list.setFilterText("home");
  EXPECT_EQ(list.visibleCount(), 1);
  list.setFilterText("current");
  EXPECT_EQ(list.visibleCount(), 3);
  // s0 (home) is hidden by the filter: selecting it clears the filter.
  EXPECT_TRUE(list.selectSnapshot(0));
  EXPECT_EQ(list.visibleCount(), 5);
  EXPECT_EQ(list.currentSnapshot(), 0);
}

TEST(SnapshotList, NewDatasetClearsTheSelection) {
  SnapshotList list;
  list.setDataset(sample(3));
  list.selectSnapshot(1);
  QSignalSpy changed(&list, &SnapshotList::currentSnapshotChanged);
  list.setDataset(sample(2));
  ASSERT_EQ(changed.count(), 1);
  EXPECT_EQ(changed.takeFirst().at(0).toInt(), -1);
  EXPECT_EQ(list.currentSnapshot(), -1);
}

}  // namespace
}  // namespace hl
