// No method returns NaN, whatever it is given: degenerate input yields a status instead.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "homing/registry.h"
#include "homing_test_util.h"

namespace hl {
namespace {

// A match with everything present: bearing, elevation and point on both sides.
Correspondence fullMatch(double home_bearing, double current_bearing, double range = 4.0) {
  auto obs = [range](double b) {
    FeatureObservation o;
    o.bearing = b;
    o.elevation = 0.2;
    o.point = Eigen::Vector3d(range * std::cos(b), range * std::sin(b), 1.2);
    return o;
  };
  return {obs(home_bearing), obs(current_bearing), 0};
}

HomingInput withCompass(std::vector<Correspondence> m, double current_compass = -0.4) {
  HomingInput in;
  in.matches = std::move(m);
  in.home_compass = 0.1;
  in.current_compass = current_compass;
  return in;
}

void expectFinite(const HomingVector& v, size_t n, const std::string& what) {
  EXPECT_TRUE(std::isfinite(v.direction)) << what;
  EXPECT_TRUE(std::isfinite(v.distance.value_or(0))) << what;
  EXPECT_TRUE(std::isfinite(v.relative_distance.value_or(0))) << what;
  EXPECT_TRUE(std::isfinite(v.heading_change.value_or(0))) << what;
  EXPECT_EQ(v.flags.size(), n) << what;
  EXPECT_GE(v.seconds, 0.0) << what;
  if (!v.ok()) {
    EXPECT_FALSE(v.reason.empty()) << what;
    EXPECT_EQ(v.direction, 0.0) << what;
    EXPECT_FALSE(v.distance.has_value()) << what;
  }
}

TEST(Degenerate, ZeroOneOrTwoMatchesGiveAStatusNotNaN) {
  for (const auto& name : methodNames()) {
    if (methodInfo(name).whole_image) continue;  // no panoramas: degenerate (holistic_methods_test)
    const auto m = makeMethod(name);
    for (size_t n = 0; n <= 2; ++n) {
      std::vector<Correspondence> matches;
      for (size_t i = 0; i < n; ++i)
        matches.push_back(fullMatch(0.5 * static_cast<double>(i), 0.5 * static_cast<double>(i) + 0.1));
      const HomingVector v = m->compute(withCompass(matches));
      expectFinite(v, n, name + " with " + std::to_string(n));
      EXPECT_EQ(v.status, HomingStatus::TooFewMatches) << name << " " << n;  // every default minimum is 3
    }
  }
}

TEST(Degenerate, IdenticalViewsAndIdenticalBearings) {
  for (const auto& name : methodNames()) {
    const auto m = makeMethod(name);
    // (a) Ten matches, all with one bearing, the same in both views (and the same compass
    // heading): no information on direction.
    const HomingVector a = m->compute(withCompass(std::vector<Correspondence>(10, fullMatch(0.3, 0.3)), 0.1));
    expectFinite(a, 10, name + " (a)");
    if (name == "hsv" || name == "rhsv") {
      // HSV reads identical views as "at home": a = 0, d = 0 is its valid answer.
      ASSERT_TRUE(a.ok()) << name;
      EXPECT_EQ(*a.distance, 0.0);
    } else {
      EXPECT_NE(a.status, HomingStatus::Ok) << name;
    }
    // (b) All matches share one home bearing and one (different) current bearing.
    const HomingVector b = m->compute(withCompass(std::vector<Correspondence>(10, fullMatch(0.3, 1.1))));
    expectFinite(b, 10, name + " (b)");
  }
}

TEST(Degenerate, NonFiniteOrMissingDataIsIgnored) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  const auto lm = randomLandmarks(20, {0, 0}, 3, 10, 0, 3, 4);
  SyntheticOptions o;
  o.view.kind = SyntheticView::Panorama;
  auto p = makeSyntheticPair(lm, test::pose(0, 0, 0), test::pose(-1, 1, 20), o);
  for (size_t i = 0; i < p.input.matches.size(); i += 2) {
    auto& c = p.input.matches[i].current;
    c.bearing = nan;
    c.elevation = inf;
    c.point = Eigen::Vector3d(nan, 1, 1);
  }
  for (const auto& name : methodNames()) {
    if (methodInfo(name).whole_image) continue;  // no matches used
    const HomingVector v = makeMethod(name)->compute(p.input);
    expectFinite(v, p.input.matches.size(), name);
    EXPECT_TRUE(v.ok()) << name << ": " << v.reason;  // half the matches are still good
    for (size_t i = 0; i < p.input.matches.size(); i += 2) EXPECT_FALSE(v.flags[i].has(MatchFlag::Used)) << name;
  }
}

TEST(Degenerate, CompassMethodsWithoutCompassSaySo) {
  const auto lm = randomLandmarks(20, {0, 0}, 3, 10, 0, 3, 4);
  auto p = makeSyntheticPair(lm, test::pose(0, 0, 0), test::pose(-1, 1, 20), {});
  p.input.current_compass.reset();
  for (const char* name : {"alv", "predsearch", "grad-aw", "grad-nw", "grad-kw"}) {
    const HomingVector v = makeMethod(name)->compute(p.input);
    expectFinite(v, p.input.matches.size(), name);
    EXPECT_EQ(v.status, HomingStatus::Degenerate) << name;
    EXPECT_NE(v.reason.find("compass"), std::string::npos) << name;
  }
  p.input.current_compass = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(makeMethod("alv")->compute(p.input).status, HomingStatus::Degenerate);
}

TEST(Degenerate, AtHomeDirectionOnlyMethodsReportDegenerate) {
  const auto lm = randomLandmarks(20, {0, 0}, 3, 10, 0, 3, 4);
  SyntheticOptions o;
  o.view.kind = SyntheticView::Panorama;
  const auto p = makeSyntheticPair(lm, test::pose(0, 0, 0), test::pose(0, 0, 40), o);  // rotated in place
  for (const auto& name : methodNames()) {
    const HomingVector v = makeMethod(name)->compute(p.input);
    expectFinite(v, p.input.matches.size(), name);
    if (v.ok()) {  // methods that know the scale may answer "distance 0"
      ASSERT_TRUE(v.distance.has_value()) << name << " claims a direction at home";
      EXPECT_NEAR(*v.distance, 0.0, 1e-9) << name;
    }
  }
}

}  // namespace
}  // namespace hl
