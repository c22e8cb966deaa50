// HomingVector, flags, the registry, and every options struct's check().
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <stdexcept>

#include "homing/preset.h"
#include "homing/registry.h"

namespace hl {
namespace {

TEST(HomingVector, StatusAndFlagsHaveStableNames) {
  EXPECT_EQ(toString(HomingStatus::Ok), "ok");
  EXPECT_EQ(toString(HomingStatus::TooFewMatches), "too-few-matches");
  EXPECT_EQ(toString(HomingStatus::Degenerate), "degenerate");
  MatchFlags f;
  EXPECT_EQ(toString(f), "");
  f.set(MatchFlag::Used);
  f.set(MatchFlag::NoDepth);
  EXPECT_TRUE(f.has(MatchFlag::Used));
  EXPECT_FALSE(f.has(MatchFlag::Outlier));
  EXPECT_EQ(toString(f), "used|no-depth");
  f.clear(MatchFlag::Used);
  f.set(MatchFlag::FilteredNear);
  f.set(MatchFlag::Outlier);
  EXPECT_EQ(toString(f), "outlier|filtered-near|no-depth");
}

TEST(HomingVector, FailureCarriesReasonAndSizedFlags) {
  const HomingVector v = failure(HomingStatus::TooFewMatches, "none", 4);
  EXPECT_FALSE(v.ok());
  EXPECT_EQ(v.reason, "none");
  EXPECT_EQ(v.flags.size(), 4u);
  EXPECT_EQ(countUsed(v.flags), 0);
}

TEST(Registry, EveryNameMakesAMethodOfThatName) {
  const auto names = methodNames();
  EXPECT_EQ(names.size(), 16u);
  EXPECT_EQ(std::set<std::string>(names.begin(), names.end()).size(), names.size());
  for (const auto& n : names) {
    const auto m = makeMethod(n);
    ASSERT_TRUE(m) << n;
    EXPECT_EQ(m->name(), n);
  }
}

TEST(Registry, UnknownNamesAndInvalidOptionsThrowWithAMessage) {
  try {
    makeMethod("sonar-only");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("unknown homing method 'sonar-only'"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("grad-kw"), std::string::npos);
  }
  HomingOptions o;
  o.rhsv.g_c = 0.0;
  try {
    makeMethod("rhsv", o);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("rhsv: g_c"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(makeMethod("hsv", o));  // only the method's own options are checked
  EXPECT_NE(o.check().find("rhsv: g_c must be in (0, 1]"), std::string::npos);
  EXPECT_EQ(HomingOptions{}.check(), "");
}

TEST(MethodTable, EveryEntryIsCitedHasAnOptionsSectionAndAMotion) {
  std::set<std::string> sections;
  for (const auto& key : presetKeys()) sections.insert(key.substr(0, key.find('.')));
  const std::regex cited(
      R"((Fang & Lyons 2018|Goedemé et al\. 2005|Schroeter & Newman 2008), section|HomingLab baseline|)"
      R"(^(Zeil, Hofmann & Chahl 2003|Möller & Vardy 2006|Franz, Schölkopf, Mallot & Bülthoff 1998|Möller, Krzykawski & Gerstmayr 2010) \()");
  for (const auto& m : methodTable()) {
    EXPECT_TRUE(std::regex_search(m.citation, cited)) << m.name << ": " << m.citation;
    EXPECT_FALSE(m.summary.empty()) << m.name;
    EXPECT_TRUE(sections.count(m.options)) << m.name << ": no preset section '" << m.options << "'";
    EXPECT_EQ(&methodInfo(m.name), &m);
  }
  // Playback drives each family as its paper does (core/playback/playback.h).
  EXPECT_EQ(methodInfo("hsv").motion, MotionKind::StereoStep);
  EXPECT_EQ(methodInfo("rhsv").motion, MotionKind::StereoSonar);
  EXPECT_EQ(methodInfo("rigid").motion, MotionKind::Metric);
  EXPECT_EQ(methodInfo("goedeme-ekf").motion, MotionKind::Structure);
  for (const char* n : {"argyros", "goedeme-ransac", "alv", "predsearch", "grad-aw", "grad-nw", "grad-kw"})
    EXPECT_EQ(methodInfo(n).motion, MotionKind::BearingOnly) << n;
  EXPECT_THROW(methodInfo("sonar-only"), std::invalid_argument);
  EXPECT_EQ(methodNamesText().substr(0, 9), "hsv, rhsv");
}

TEST(MethodTable, DocsMethodsMdIsTheGeneratedTable) {
  const char* root = std::getenv("HOMINGLAB_SOURCE_ROOT");
  ASSERT_NE(root, nullptr);
  std::ifstream in(std::string(root) + "/docs/methods.md");
  ASSERT_TRUE(in) << "docs/methods.md is missing: hominglab-cli methods --markdown > docs/methods.md";
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), methodTableMarkdown()) << "regenerate: hominglab-cli methods --markdown > docs/methods.md";
}

// Each mutation must make check() name the offending field.
template <class Options, class Mutate>
void expectRejected(Mutate mutate, const std::string& field) {
  Options o;
  EXPECT_EQ(o.check(), "") << "defaults must be valid";
  mutate(o);
  EXPECT_NE(o.check().find(field), std::string::npos) << "'" << o.check() << "' should name " << field;
}

TEST(OptionsCheck, RejectsImpossibleValues) {
  const double nan = std::nan("");
  expectRejected<HsvOptions>([](auto& o) { o.g_a = 0; }, "g_a");
  expectRejected<HsvOptions>([](auto& o) { o.g_d = 1.5; }, "g_d");
  expectRejected<HsvOptions>([](auto& o) { o.tol = -0.1; }, "tol");
  expectRejected<HsvOptions>([nan](auto& o) { o.dtol = nan; }, "dtol");
  expectRejected<HsvOptions>([](auto& o) { o.min_matches = 0; }, "min_matches");
  expectRejected<HsvOptions>(
      [](auto& o) {
        o.outlier_rejection = OutlierRejection::Ransac;
        o.ransac.iterations = 0;
      },
      "ransac: iterations");
  expectRejected<RhsvOptions>([](auto& o) { o.near_start = -1; }, "near_start");
  expectRejected<RhsvOptions>([](auto& o) { o.g_c = 2; }, "g_c");
  expectRejected<RhsvOptions>([](auto& o) { o.sonar.d0 = 0; }, "sonar: d0");
  expectRejected<RhsvOptions>([](auto& o) { o.hsv.g_a = 2; }, "g_a");
  expectRejected<ArgyrosOptions>([](auto& o) { o.max_pairs = 0; }, "max_pairs");
  expectRejected<GoedemeRansacOptions>([](auto& o) { o.iterations = 0; }, "iterations");
  expectRejected<GoedemeRansacOptions>([](auto& o) { o.inlier_tolerance = 0; }, "inlier_tolerance");
  expectRejected<GoedemeRansacOptions>([](auto& o) { o.min_elevation = 2.0; }, "min_elevation");
  expectRejected<GoedemeRansacOptions>([](auto& o) { o.min_inliers = 1; }, "min_inliers");
  expectRejected<GoedemeEkfOptions>([](auto& o) { o.map.bearing_sigma = 0; }, "map: bearing_sigma");
  expectRejected<GoedemeEkfOptions>([](auto& o) { o.goal.iterations = 0; }, "goal: iterations");
  expectRejected<GoedemeEkfOptions>([](auto& o) { o.init_distance_sigma = -1; }, "init_distance_sigma");
  expectRejected<AlvOptions>([](auto& o) { o.min_matches = 0; }, "min_matches");
  expectRejected<PredSearchOptions>([](auto& o) { o.search_step = 0; }, "search_step");
  expectRejected<PredSearchOptions>([](auto& o) { o.delta = 20; }, "delta must be smaller");
  expectRejected<PredSearchOptions>([](auto& o) { o.distance = -1; }, "distance");
  expectRejected<GradientOptions>([](auto& o) { o.kernel_k = 0; }, "kernel_k");
  expectRejected<RigidOptions>([](auto& o) { o.ransac.threshold = 0; }, "ransac: threshold");
  expectRejected<RigidOptions>([](auto& o) { o.min_matches = 1; }, "min_matches");
}

TEST(OptionsCheck, DefaultsAreThePapersValues) {
  const HomingOptions o;
  EXPECT_DOUBLE_EQ(o.hsv.g_a, 0.9);  // Fang & Lyons 2018 Table 4.1
  EXPECT_DOUBLE_EQ(o.hsv.g_d, 0.9);
  EXPECT_DOUBLE_EQ(rad2deg(o.hsv.tol), 15.0);
  EXPECT_DOUBLE_EQ(o.hsv.dtol, 0.25);
  EXPECT_EQ(o.hsv.stop_rule, StopRule::BothWithin);
  EXPECT_DOUBLE_EQ(o.rhsv.g_c, 0.5);
  EXPECT_DOUBLE_EQ(o.rhsv.near_start, 1.5);
  EXPECT_DOUBLE_EQ(o.rhsv.sonar.d0, 1.5);
  EXPECT_EQ(o.rhsv.tilt_model, TiltModel::Level);
  EXPECT_DOUBLE_EQ(rad2deg(o.rhsv.sonar.min_valley_width), 45.0);  // pi / 4
  EXPECT_DOUBLE_EQ(rad2deg(o.rhsv.sonar.side_clearance), 22.5);    // pi / 8
  EXPECT_EQ(o.goedeme_ransac.iterations, 200);                     // Goedemé et al. 2005
  EXPECT_DOUBLE_EQ(rad2deg(o.predsearch.search_step), 1.0);        // docs/algorithms.md section 5
  EXPECT_DOUBLE_EQ(o.predsearch.delta, 0.2);
  EXPECT_DOUBLE_EQ(o.predsearch.distance, 10.0);
  EXPECT_DOUBLE_EQ(rad2deg(o.gradient.kernel_k), 2.0);  // Schroeter & Newman 2008
}

TEST(OptionsEnums, RoundTripThroughTheirNames) {
  for (auto r : {StopRule::BothWithin, StopRule::Paper}) EXPECT_EQ(stopRuleFromString(toString(r)), r);
  for (auto a : {Aggregate::Mean, Aggregate::Median}) EXPECT_EQ(aggregateFromString(toString(a)), a);
  for (auto x : {OutlierRejection::None, OutlierRejection::Ransac})
    EXPECT_EQ(outlierRejectionFromString(toString(x)), x);
  for (auto t : {TiltModel::Level, TiltModel::PaperEq6}) EXPECT_EQ(tiltModelFromString(toString(t)), t);
  for (auto c : {PredSearchCost::Squared, PredSearchCost::Absolute})
    EXPECT_EQ(predSearchCostFromString(toString(c)), c);
  EXPECT_EQ(toString(TiltModel::PaperEq6), "paper-eq6");
  EXPECT_FALSE(stopRuleFromString("either").has_value());
}

}  // namespace
}  // namespace hl
