// The playback summary: stop-reason meanings (one table, followed by the runner and the docs)
// and the per-step series the GUI plots.
#include "playback/run_summary.h"

#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <set>

#include "geometry/angles.h"
#include "testing.h"

namespace hl {
namespace {

std::set<std::string> tableNames() {
  std::set<std::string> names;
  for (const StopReason& r : stopReasons()) {
    EXPECT_FALSE(std::string(r.meaning).empty()) << r.name;
    EXPECT_EQ(stopReasonMeaning(r.name), r.meaning);
    names.insert(r.name);
  }
  return names;
}

TEST(RunSummary, EveryStopReasonOfTheRunnerAndTheDocsHasItsMeaning) {
  const std::set<std::string> table = tableNames();
  EXPECT_EQ(table.size(), stopReasons().size()) << "a name twice";
  EXPECT_EQ(stopReasonMeaning("no-such-reason"), "");
  // Every reason the runner writes: a quoted word given to finish(), stop or stop_reason, or
  // a kebab-case one chosen by ?: inside finish().
  const std::string runner = test::readText(test::sourceRoot() / "core/playback/playback.cpp");
  const std::regex said(
      R"re((?:(?:finish\(|stop = |stop_reason = )"([a-z]+(?:-[a-z]+)*)")|(?:[?:] \(?"([a-z]+(?:-[a-z]+)+)"))re");
  std::set<std::string> written;
  for (auto it = std::sregex_iterator(runner.begin(), runner.end(), said); it != std::sregex_iterator(); ++it)
    written.insert((*it)[1].matched ? (*it)[1].str() : (*it)[2].str());
  EXPECT_EQ(written, table);
  // docs/playback.md's table lists the same names.
  const std::string docs = test::readText(test::sourceRoot() / "docs/playback.md");
  const std::regex row(R"(\n\| `([a-z-]+)` \|)");
  std::set<std::string> documented;
  for (auto it = std::sregex_iterator(docs.begin(), docs.end(), row); it != std::sregex_iterator(); ++it)
    documented.insert((*it)[1]);
  EXPECT_EQ(documented, table);
}

TEST(RunSummary, SeriesFollowTheStepsAgainstTheTrueHome) {
  PlaybackRun run;
  run.home = Pose{2.0, 0.0, 0.0};
  PlaybackStep a;  // at the origin facing +y: home is at -90 degrees in the robot frame
  a.pose = Pose{0.0, 0.0, deg2rad(90.0)};
  a.vector.status = HomingStatus::Ok;
  a.vector.direction = deg2rad(-80.0);
  a.matches = 120;
  a.vector.used = 100;
  a.seconds = 0.25;
  a.error = 2.0;
  PlaybackStep b;  // failed: no direction error
  b.pose = Pose{1.0, 0.0, 0.0};
  b.vector.status = HomingStatus::TooFewMatches;
  b.matches = 3;
  b.vector.used = 3;  // a failed vector used nothing
  b.seconds = 0.05;
  b.error = 1.0;
  PlaybackStep c;  // wrapped: -170 against the true 180 degrees is 10 off
  c.pose = Pose{3.0, 0.0, 0.0};
  c.vector.status = HomingStatus::Ok;
  c.vector.direction = deg2rad(-170.0);
  c.error = 1.0;
  run.steps = {a, b, c};
  const StepSeries s = stepSeries(run);
  ASSERT_EQ(s.distance_m.size(), 3u);
  EXPECT_EQ(s.distance_m, (std::vector<double>{2.0, 1.0, 1.0}));
  EXPECT_NEAR(s.direction_error_deg[0], 10.0, 1e-9);
  EXPECT_TRUE(std::isnan(s.direction_error_deg[1]));
  EXPECT_NEAR(s.direction_error_deg[2], 10.0, 1e-9);
  EXPECT_EQ(s.matches, (std::vector<double>{120, 3, 0}));
  EXPECT_EQ(s.used, (std::vector<double>{100, 0, 0}));
  EXPECT_NEAR(s.step_ms[0], 250.0, 1e-9);
  EXPECT_NEAR(runSeconds(run), 0.30, 1e-12);
}

}  // namespace
}  // namespace hl
