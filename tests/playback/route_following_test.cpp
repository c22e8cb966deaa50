// Route following by perfect memory (playback/route_following.h, eval/route_world.h): the
// route's poses and distances, the closed loop in the field world from off the route, the
// "lost" and "collision"-free ends, bad routes and cancellation.
#include <gtest/gtest.h>

#include <sstream>

#include "eval/playback_request.h"
#include "eval/route_output.h"
#include "eval/route_world.h"
#include "geometry/angles.h"
#include "playback/route_following.h"
#include "testing.h"

namespace hl {
namespace {

RouteWorldRequest fieldRoute() {
  RouteWorldRequest r;
  r.world = "field";
  r.view_size = "180x40";
  r.world_options.render.supersample = 1;
  r.world_options.render.threads = 2;
  r.waypoints = {{-3, -3}, {2, -3}, {2, 1}};
  return r;
}

// route.csv without its timing column.
std::string routeCsvWithoutTiming(const std::string& csv) {
  std::istringstream in(csv);
  std::string line, out;
  while (std::getline(in, line)) out += line.substr(0, line.rfind(',')) + "\n";
  return out;
}

TEST(RoutePoses, EverySpacingAlongTheWaypointsEndIncluded) {
  const std::vector<Pose> p = routePoses({{0, 0}, {1, 0}, {1, 0.5}}, 0.3);
  // Arc length 1.5: 0, 0.3, ..., 1.2, then the end (1.5).
  ASSERT_EQ(p.size(), 6u);
  EXPECT_NEAR(p[3].x, 0.9, 1e-12);
  EXPECT_NEAR(p[3].heading, 0.0, 1e-12);
  EXPECT_NEAR(p[4].x, 1.0, 1e-12);
  EXPECT_NEAR(p[4].y, 0.2, 1e-12);
  EXPECT_NEAR(p[4].heading, kPi / 2, 1e-12);
  EXPECT_NEAR(p.back().y, 0.5, 1e-12);
  EXPECT_THROW(routePoses({{0, 0}}, 0.3), std::invalid_argument);
  EXPECT_THROW(routePoses({{0, 0}, {0, 0}}, 0.3), std::invalid_argument);
  EXPECT_THROW(routePoses({{0, 0}, {1, 0}}, 0.0), std::invalid_argument);
  // A route shorter than the spacing keeps its start and its end.
  const std::vector<Pose> short_route = routePoses({{0, 0}, {0.05, 0}}, 0.2);
  ASSERT_EQ(short_route.size(), 2u);
  EXPECT_EQ(short_route[0].x, 0.0);
  EXPECT_EQ(short_route[1].x, 0.05);
  // Absurd routes are refused before anything is rendered.
  EXPECT_THROW(routePoses({{0, 0}, {1e12, 0}}, 0.2), std::invalid_argument);
  EXPECT_THROW(routePoses({{0, 0}, {std::nan(""), 0}}, 0.2), std::invalid_argument);
  EXPECT_THROW(routePoses({{0, 0}, {INFINITY, 0}}, 0.2), std::invalid_argument);
}

TEST(RoutePoses, DistanceAndProgressAlongThePolyline) {
  const std::vector<Pose> p = routePoses({{0, 0}, {2, 0}, {2, 2}}, 0.5);
  const RouteDistance d = routeDistance(p, {1.2, 0.4});
  EXPECT_NEAR(d.distance, 0.4, 1e-12);
  EXPECT_NEAR(d.along, 1.2, 1e-12);
  const RouteDistance corner = routeDistance(p, {2.3, 1.0});
  EXPECT_NEAR(corner.distance, 0.3, 1e-12);
  EXPECT_NEAR(corner.along, 3.0, 1e-12);
}

TEST(RouteFollowing, FollowsTheRouteInTheFieldWorldFromOffTheRoute) {
  RouteWorldRequest r = fieldRoute();
  r.start = Pose{.x = -3.0, .y = -2.75, .heading = deg2rad(35)};
  const RouteWorldResult a = runRouteInWorld(r);
  const RouteRun& run = a.run;
  EXPECT_EQ(run.stop_reason, "end-reached") << routeOutcomeText(run);
  EXPECT_TRUE(run.reached_end);
  EXPECT_EQ(run.route.size(), 46u);  // 9 m every 0.2 m, end included
  // Perfect memory restores the heading, not the offset: the robot runs parallel to the route.
  EXPECT_LT(run.max_route_distance, 0.5);
  EXPECT_GT(run.path_length, 7.0);
  // The first view turns the robot from 35 degrees back to the route's heading 0.
  ASSERT_FALSE(run.steps.empty());
  EXPECT_NEAR(rad2deg(run.steps[0].heading_change), -35.0, 5.0);
  // Snapshots are visited in order, give or take one.
  int last = 0;
  for (const RouteStep& s : run.steps) {
    EXPECT_GE(s.snapshot, last - 1);
    last = std::max(last, s.snapshot);
  }
  // The same run again gives the same bytes.
  EXPECT_EQ(routeCsvWithoutTiming(routeStepsCsv(runRouteInWorld(r).run)), routeCsvWithoutTiming(routeStepsCsv(run)));

  const test::TempDir dir;
  writeRouteRun(dir.path() / "out", run, *a.environment, routeWorldRequestJson(r, "test"));
  for (const char* f : {"route.csv", "run.json", "track.svg"})
    EXPECT_TRUE(std::filesystem::exists(dir.path() / "out" / f));
  EXPECT_NE(test::readText(dir.path() / "out" / "run.json").find("\"stop_reason\": \"end-reached\""),
            std::string::npos);
}

TEST(RouteFollowing, EndsLostFarFromTheRoute) {
  RouteWorldRequest r = fieldRoute();
  r.start = Pose{.x = 0.0, .y = 0.0};
  r.route.lost_distance = 1.0;
  const RouteRun run = runRouteInWorld(r).run;
  EXPECT_EQ(run.stop_reason, "lost");
  EXPECT_FALSE(run.reached_end);
  EXPECT_EQ(run.steps.size(), 1u);
}

TEST(RouteFollowing, RefusesRoutesThroughObstaclesAndBadOptions) {
  RouteWorldRequest r = fieldRoute();
  r.world = "room-grid";
  r.waypoints = {{0, 0}, {-2.8, -2.7}};  // into the desk along the west wall
  try {
    runRouteInWorld(r);
    FAIL() << "no error";
  } catch (const PlaybackRequestError& e) {
    EXPECT_EQ(e.field, "waypoints");
    EXPECT_NE(e.what_only.find("obstacle"), std::string::npos) << e.what();
  }
  r = fieldRoute();
  r.route.step_length = 0;
  EXPECT_THROW(runRouteInWorld(r), std::invalid_argument);
  r = fieldRoute();
  r.world = "moon";
  EXPECT_THROW(runRouteInWorld(r), PlaybackRequestError);
}

TEST(RouteFollowing, StopsWhenCancelled) {
  CancelFlag cancel{true};
  EXPECT_THROW(runRouteInWorld(fieldRoute(), JobContext(&cancel, nullptr)), Cancelled);
}

}  // namespace
}  // namespace hl
