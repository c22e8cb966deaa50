// Goedemé et al.'s filters on simulated bearing sequences: the local map EKF (convergence,
// covariance, consistency by NEES, dropping features), the goal EKF, and the whole tracker.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <utility>

#include "homing/goal_ekf.h"
#include "homing/goedeme_ekf.h"
#include "homing/local_map_ekf.h"
#include "homing_test_util.h"

namespace hl {
namespace {

using test::pose;

// Truth of one run in the filter's own (metric) map frame.
struct Truth {
  Eigen::Vector4d robot{0, 0, 0, 0.3};    // x, y, psi, v
  std::vector<Eigen::Vector2d> features;  // (d, theta) about the start
};

struct Sim {
  LocalMapEkfOptions o;
  double turn = 0.2;  // rad/s, commanded
  double dt = 0.1;
};

// One constant-velocity step with the filter's own process noise, then noisy bearings.
std::vector<std::pair<int, double>> stepTruth(Truth& t, const Sim& s, SplitMixRng& rng, const std::vector<int>& ids) {
  const double a = rng.gaussian(s.o.accel_sigma), w = rng.gaussian(s.o.turn_sigma);
  Eigen::Vector4d& r = t.robot;
  const double c = std::cos(r(2)), sn = std::sin(r(2));
  r(0) += (r(3) * s.dt + 0.5 * a * s.dt * s.dt) * c;
  r(1) += (r(3) * s.dt + 0.5 * a * s.dt * s.dt) * sn;
  r(2) = wrap(r(2) + (s.turn + w) * s.dt);
  r(3) += a * s.dt;
  std::vector<std::pair<int, double>> z;
  for (int id : ids) {
    const auto& f = t.features[static_cast<size_t>(id)];
    const double b = polarBearing(r.head<3>(), f(0), f(1)).bearing;
    z.emplace_back(id, wrap(b + rng.gaussian(s.o.bearing_sigma)));
  }
  return z;
}

// Normalised estimation error squared over the dimensions with non-zero variance.
double nees(const LocalMapEkf& ekf, const Truth& t, int* dof) {
  const Eigen::VectorXd& x = ekf.state();
  Eigen::VectorXd truth(x.size());
  truth.head<4>() = t.robot;
  for (size_t k = 0; k < ekf.ids().size(); ++k)
    truth.segment<2>(4 + 2 * static_cast<Eigen::Index>(k)) = t.features[static_cast<size_t>(ekf.ids()[k])];
  std::vector<Eigen::Index> keep;
  for (Eigen::Index i = 0; i < x.size(); ++i)
    if (ekf.covariance()(i, i) > 1e-14) keep.push_back(i);
  const auto n = static_cast<Eigen::Index>(keep.size());
  Eigen::VectorXd e(n);
  Eigen::MatrixXd P(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Index a = keep[static_cast<size_t>(i)];
    e(i) = (a == 2 || (a >= 4 && a % 2 == 1)) ? wrap(x(a) - truth(a)) : x(a) - truth(a);
    for (Eigen::Index j = 0; j < n; ++j) P(i, j) = ekf.covariance()(a, keep[static_cast<size_t>(j)]);
  }
  *dof = static_cast<int>(n);
  return e.dot(P.ldlt().solve(e));
}

// A run: 12 features 2-8 m from the start, prior distance error `rel_sigma` (relative),
// 0.3 deg bearings, scale on feature 0, 80 steps. `drop` = features lost at step 40.
struct MapRun {
  double nees = 0, nees_after_drop = 0;
  int dof = 0, dof_after_drop = 0;
  double trace_before = 0, trace_after = 0, rel_err_before = 0, rel_err_after = 0, pose_err = 0;
};

MapRun simulate(std::uint64_t seed, const std::vector<int>& drop, double rel_sigma = 0.1, int iterations = 1) {
  SplitMixRng rng(seed);
  Sim s;
  s.o.bearing_sigma = deg2rad(0.3);
  s.o.initial_speed_sigma = 0.1;
  s.o.update_iterations = iterations;
  Truth t;
  std::vector<MapFeature> init;
  std::vector<int> ids;
  for (int i = 0; i < 12; ++i) {
    t.features.emplace_back(rng.uniform(2, 8), rng.uniform(-kPi, kPi));
    const double sd = rel_sigma * t.features.back()(0), sb = s.o.bearing_sigma;
    init.push_back({i, t.features.back()(0) + (i == 0 ? 0.0 : rng.gaussian(sd)),
                    t.features.back()(1) + rng.gaussian(sb), sd * sd, sb * sb});
    ids.push_back(i);
  }
  s.o.initial_speed = t.robot(3) + rng.gaussian(s.o.initial_speed_sigma);
  LocalMapEkf ekf(s.o);
  ekf.initialize(init, 0);
  MapRun r;
  auto featureStats = [&](double* trace, double* rel) {
    *trace = 0;
    *rel = 0;
    for (int id : ekf.ids()) {
      const Eigen::Index k = ekf.slot(id);
      *trace += ekf.covariance()(k, k);
      *rel +=
          std::abs(ekf.state()(k) / t.features[static_cast<size_t>(id)](0) - 1) / static_cast<double>(ekf.ids().size());
    }
  };
  featureStats(&r.trace_before, &r.rel_err_before);
  for (int step = 1; step <= 80; ++step) {
    ekf.predict(s.dt, s.turn);
    ekf.update(stepTruth(t, s, rng, ids));
    if (step == 40 && !drop.empty()) {
      r.nees = nees(ekf, t, &r.dof);
      for (int id : drop) {
        EXPECT_TRUE(ekf.drop(id));
        std::erase(ids, id);
      }
    }
  }
  featureStats(&r.trace_after, &r.rel_err_after);
  if (drop.empty()) {
    r.nees = nees(ekf, t, &r.dof);
  } else {
    r.nees_after_drop = nees(ekf, t, &r.dof_after_drop);
  }
  r.pose_err = (ekf.pose().head<2>() - t.robot.head<2>()).norm();
  return r;
}

TEST(LocalMapEkf, ConvergesToTheTruthAndItsCovarianceShrinks) {
  const MapRun r = simulate(1, {}, 0.2);
  std::printf(
      "[ measured ] local map EKF, 80 steps: feature distance error %.1f%% -> %.1f%%, distance variance sum "
      "%.3f -> %.4f, pose error %.3f m\n",
      100 * r.rel_err_before, 100 * r.rel_err_after, r.trace_before, r.trace_after, r.pose_err);
  // Measured 17.7 % -> 0.90 %, 15.7 -> 0.0817 and 0.0161 m (homing_test, seed 1, 2026-12-17);
  // margins of about 10 % (5 % on the variance, two-sided: overconfidence fails too).
  EXPECT_LT(r.rel_err_after, 0.01);
  EXPECT_NEAR(r.trace_after, 0.0817, 0.004);
  EXPECT_LT(r.pose_err, 0.018);
}

// P(a, x), the regularised lower incomplete gamma function: its series below a + 1, else
// Lentz's continued fraction for 1 - P (Numerical Recipes 6.2).
double gammaP(double a, double x) {
  if (x <= 0) return 0;
  const double front = std::exp(-x + a * std::log(x) - std::lgamma(a));
  if (x < a + 1) {
    double term = 1 / a, sum = term;
    for (int n = 1; n < 100000 && term > sum * 1e-17; ++n) sum += (term *= x / (a + n));
    return sum * front;
  }
  double b = x + 1 - a, c = 1e300, d = 1 / b, h = d;
  for (int n = 1; n < 100000; ++n) {
    const double an = -n * (n - a);
    b += 2;
    d = 1 / (an * d + b);
    c = b + an / c;
    h *= c * d;
    if (std::abs(c * d - 1) < 1e-16) break;
  }
  return 1 - h * front;
}

// The p quantile of chi-square(k), by bisection.
double chiSquareQuantile(double p, double k) {
  double lo = 0, hi = k + 40 * std::sqrt(2 * k) + 40;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (gammaP(k / 2, mid / 2) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// The band holding 95 % of the means of `runs` independent chi-square(dof) values (their
// sum is chi-square(runs * dof)): where a consistent filter's mean NEES lies.
std::pair<double, double> meanNeesBand(int runs, int dof) {
  const double k = static_cast<double>(runs) * dof;
  return {chiSquareQuantile(0.025, k) / runs, chiSquareQuantile(0.975, k) / runs};
}

TEST(ChiSquare, QuantilesMatchClosedForms) {
  for (double p : {0.025, 0.5, 0.975}) EXPECT_NEAR(chiSquareQuantile(p, 2), -2 * std::log(1 - p), 1e-12) << p;
  EXPECT_NEAR(chiSquareQuantile(0.95, 1), 3.841458820694124, 1e-12);  // 1.959964^2
  // Large k: the Wilson-Hilferty approximation holds to about 1e-5 relative.
  const double k = 8100, z = 1.959963984540054;
  EXPECT_NEAR(chiSquareQuantile(0.975, k) / (k * std::pow(1 - 2 / (9 * k) + z * std::sqrt(2 / (9 * k)), 3)), 1, 1e-5);
}

// Mean NEES of runs with seeds 100 ... 100 + runs - 1 (independent: one NEES per run), at
// step 80 without dropping and after dropping features 3, 7 and 9 at step 40.
struct MeanNees {
  double all = 0, dropped = 0;
  int dof = 0, dof_dropped = 0;
};

MeanNees meanNees(int runs, double rel_sigma) {
  MeanNees m;
  for (int k = 0; k < runs; ++k) {
    const MapRun a = simulate(100 + static_cast<std::uint64_t>(k), {}, rel_sigma);
    const MapRun b = simulate(100 + static_cast<std::uint64_t>(k), {3, 7, 9}, rel_sigma);
    m.all += a.nees / runs;
    m.dof = a.dof;
    m.dropped += b.nees_after_drop / runs;
    m.dof_dropped = b.dof_after_drop;
  }
  return m;
}

constexpr int kNeesRuns = 300;

TEST(LocalMapEkf, IsConsistentByNeesAndStaysSoAfterDroppingFeatures) {
  // With 1 % prior distance errors the linearisation errors are negligible: the mean NEES
  // lies in the band of a consistent filter.
  const MeanNees m = meanNees(kNeesRuns, 0.01);
  const auto [lo, hi] = meanNeesBand(kNeesRuns, m.dof);
  const auto [lo_d, hi_d] = meanNeesBand(kNeesRuns, m.dof_dropped);
  std::printf(
      "[ measured ] 1%% prior distance error: mean NEES over %d runs %.2f (dof %d, 95%% band %.2f..%.2f); after "
      "dropping 3 features %.2f (dof %d, band %.2f..%.2f)\n",
      kNeesRuns, m.all, m.dof, lo, hi, m.dropped, m.dof_dropped, lo_d, hi_d);
  EXPECT_EQ(m.dof, 4 + 2 * 12 - 1);  // the scale distance has zero variance
  EXPECT_EQ(m.dof_dropped, m.dof - 6);
  EXPECT_GT(m.all, lo);
  EXPECT_LT(m.all, hi);
  EXPECT_GT(m.dropped, lo_d);
  EXPECT_LT(m.dropped, hi_d);
}

TEST(LocalMapEkf, TenPercentPriorDistanceErrorsMakeItSlightlyOverconfident) {
  // The linearisation error starts to show: the mean NEES is 2-3 % above its dof (3,000 runs:
  // 27.59 and 21.40, above the bands 26.74..27.26 and 20.77..21.23; 1 % errors: 26.83, 20.85).
  const MeanNees m = meanNees(kNeesRuns, 0.1);
  const auto [lo, hi] = meanNeesBand(kNeesRuns, m.dof);
  const auto [lo_d, hi_d] = meanNeesBand(kNeesRuns, m.dof_dropped);
  std::printf(
      "[ measured ] 10%% prior distance error: mean NEES over %d runs %.2f (dof %d, 95%% band %.2f..%.2f); after "
      "dropping 3 features %.2f (dof %d, band %.2f..%.2f)\n",
      kNeesRuns, m.all, m.dof, lo, hi, m.dropped, m.dof_dropped, lo_d, hi_d);
  EXPECT_GT(m.all, lo);  // not underconfident
  EXPECT_GT(m.dropped, lo_d);
  // Measured 1.032 and 1.024 times the dof (homing_test, 2026-12-17); margin for compiler and
  // libm differences (bearing noise 10 % below the truth in the filter gives 1.25).
  EXPECT_LT(m.all / m.dof, 1.05);
  EXPECT_LT(m.dropped / m.dof_dropped, 1.04);
}

TEST(LocalMapEkf, LargePriorDistanceErrorsMakeThePlainEkfOverconfident) {
  // Documented limitation of Goedemé et al.'s polar parametrisation: with 20 % prior distance
  // uncertainty against 0.3 deg bearings the linearisation fails and the plain EKF becomes
  // overconfident; the iterated update (update_iterations > 1) removes most of it.
  const int runs = 40;
  double plain = 0, iterated = 0, dof = 0;
  for (int k = 0; k < runs; ++k) {
    plain += simulate(100 + static_cast<std::uint64_t>(k), {}, 0.2, 1).nees / runs;
    const MapRun r = simulate(100 + static_cast<std::uint64_t>(k), {}, 0.2, 3);
    iterated += r.nees / runs;
    dof = r.dof;
  }
  std::printf("[ measured ] 20%% prior distance error: mean NEES plain EKF %.0f, iterated EKF %.0f (dof %.0f)\n", plain,
              iterated, dof);
  // Measured 24.3 and 1.92 times the dof (homing_test, 2026-12-17); margins of about 5 %.
  EXPECT_GT(plain / dof, 23.0);
  EXPECT_LT(iterated / dof, 2.0);
}

TEST(LocalMapEkf, DroppingRemovesRowsAndColumnsAndKeepsTheRest) {
  LocalMapEkf ekf;
  ekf.initialize({{0, 2, 0.1, 0, 1e-4}, {1, 3, 1.0, 0.1, 1e-4}, {2, 4, -1.0, 0.2, 1e-4}}, 0);
  ekf.predict(0.1);
  ekf.update({{0, 0.1}, {1, 0.98}, {2, -1.01}});
  const Eigen::VectorXd before = ekf.state();
  const Eigen::MatrixXd P = ekf.covariance();
  ASSERT_TRUE(ekf.drop(1));
  EXPECT_FALSE(ekf.drop(1));
  ASSERT_EQ(ekf.state().size(), 8);
  EXPECT_EQ(ekf.ids(), (std::vector<int>{0, 2}));
  EXPECT_EQ(ekf.state().head(6), before.head(6));
  EXPECT_EQ(ekf.state().tail(2), before.tail(2));
  EXPECT_EQ(ekf.covariance().topLeftCorner(6, 6), P.topLeftCorner(6, 6));
  EXPECT_EQ(ekf.covariance().bottomRightCorner(2, 2), P.bottomRightCorner(2, 2));
  EXPECT_EQ(ekf.covariance().topRightCorner(6, 2), P.block(0, 8, 6, 2));
}

TEST(LocalMapEkf, DroppingTheScaleFeatureReanchorsTheScale) {
  SplitMixRng rng(5);
  Sim s;
  Truth t;
  std::vector<MapFeature> init;
  std::vector<int> ids;
  for (int i = 0; i < 8; ++i) {
    t.features.emplace_back(rng.uniform(2, 8), rng.uniform(-kPi, kPi));
    const double sd = 0.2 * t.features.back()(0);
    init.push_back({i, t.features.back()(0) + (i == 0 ? 0.0 : rng.gaussian(sd)), t.features.back()(1), sd * sd, 1e-4});
    ids.push_back(i);
  }
  LocalMapEkf ekf(s.o);
  ekf.initialize(init, 0);
  for (int step = 1; step <= 60; ++step) {
    ekf.predict(s.dt, s.turn);
    ekf.update(stepTruth(t, s, rng, ids));
    if (step == 30) {
      ekf.drop(0);
      std::erase(ids, 0);
      ASSERT_GE(ekf.scaleFeature(), 1);
      const Eigen::Index j = ekf.slot(ekf.scaleFeature());
      EXPECT_EQ(ekf.covariance()(j, j), 0.0);
      EXPECT_EQ(ekf.covariance().row(j).norm(), 0.0);
    }
  }
  const Eigen::Index j = ekf.slot(ekf.scaleFeature());
  EXPECT_EQ(ekf.covariance().row(j).norm(), 0.0);  // still fixed after 30 more updates
  EXPECT_TRUE(ekf.state().allFinite());
  const double min_eig = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(ekf.covariance()).eigenvalues().minCoeff();
  EXPECT_GT(min_eig, -1e-12);
  // In the new gauge the map is the truth scaled by d_j(estimate) / d_j(truth).
  const double scale = ekf.state()(j) / t.features[static_cast<size_t>(ekf.scaleFeature())](0);
  EXPECT_LT((ekf.pose().head<2>() - scale * t.robot.head<2>()).norm(), 0.05);
}

TEST(GoalEkf, RecoversTheGoalFromItsBearingsWithoutCountingThemTwice) {
  LocalMapEkf map;
  std::vector<MapFeature> f;
  SplitMixRng rng(9);
  for (int i = 0; i < 10; ++i) f.push_back({i, rng.uniform(2, 8), rng.uniform(-kPi, kPi), 1e-6, 1e-8});
  map.initialize(f, 0);
  const Eigen::Vector3d goal(std::sqrt(5.0), std::atan2(1.0, 2.0), deg2rad(30));
  const Eigen::Vector3d pose_g(2, 1, goal(2));
  std::vector<std::pair<int, double>> z;
  for (const auto& m : f) z.emplace_back(m.id, polarBearing(pose_g, m.distance, m.bearing).bearing);
  GoalEkf g;
  Eigen::Matrix3d P0 = Eigen::Vector3d(0.3 * 0.3, 0.1 * 0.1, 0.1 * 0.1).asDiagonal();
  g.initialize({goal(0) * 1.2, goal(1) + deg2rad(5), goal(2) - deg2rad(5)}, P0);
  g.refine(map, z);
  // Measured 0.0044, 5.0e-4 and variances at most P0 / 38 (homing_test, 2026-12-17); margins
  // of about 15 %. The prior still pulls a little (MAP estimate).
  EXPECT_LT((g.state() - goal).norm(), 0.005);
  EXPECT_NEAR(g.position().x(), 2.0, 6e-4);
  for (int i = 0; i < 3; ++i) EXPECT_LT(g.covariance()(i, i), P0(i, i) / 30);
  const Eigen::Vector3d once = g.state();
  const Eigen::Matrix3d P1 = g.covariance();
  g.refine(map, z);  // the same measurement again: same answer, no false confidence
  EXPECT_LT((g.state() - once).norm(), 1e-12);
  EXPECT_LT((g.covariance() - P1).norm(), 1e-15);
}

// Home H, start S; the robot drives from S for 4 s at 0.3 m/s, tracking the matched features.
struct TrackScenario {
  std::vector<Eigen::Vector3d> lm;
  SyntheticPair start;
  std::vector<TrackedFrame> frames;
  Pose end;
};

TrackScenario trackScenario(std::uint64_t seed, int lose_at = -1) {
  TrackScenario sc;
  SplitMixRng rng(seed);
  while (sc.lm.size() < 30) {
    const Eigen::Vector3d p(rng.uniform(-8, 6), rng.uniform(-6, 7), rng.uniform(0.0, 3.0));
    if (std::abs(p.z() - 0.4) > 0.3 && std::hypot(p.x() + 1.5, p.y() - 0.7) > 2.5) sc.lm.push_back(p);
  }
  SyntheticOptions o;
  o.view.kind = SyntheticView::Panorama;
  o.view.points = false;
  o.view.bearing_sigma = o.view.elevation_sigma = deg2rad(0.2);
  o.seed = rng.next();
  Pose cur = pose(-3, 1.5, -20);
  sc.start = makeSyntheticPair(sc.lm, pose(0, 0, 0), cur, o);
  SyntheticViewOptions track_view = o.view;
  for (int k = 1; k <= 40; ++k) {
    const double dt = 0.1, turn = 0.15;
    cur.x += 0.3 * dt * std::cos(cur.heading);
    cur.y += 0.3 * dt * std::sin(cur.heading);
    cur.heading = wrap(cur.heading + turn * dt);
    sc.frames.push_back(makeTrackedFrame(sc.start, sc.lm, cur, dt, turn, track_view, rng));
    if (lose_at >= 0 && k >= lose_at)
      for (size_t i = 0; i < 5; ++i) sc.frames.back().bearings[i].reset();
  }
  sc.end = cur;
  return sc;
}

TEST(GoedemeTracker, TrackingRefinesTheHomingVectorAlongTheWay) {
  GoedemeEkfOptions o;
  o.map.bearing_sigma = o.goal.bearing_sigma = deg2rad(0.2);
  double err0 = 0, err = 0, rel = 0, head = 0;
  const int n = 10;
  for (int k = 0; k < n; ++k) {
    const TrackScenario sc = trackScenario(30 + static_cast<std::uint64_t>(k));
    GoedemeTracker t(o);
    const HomingVector v0 = t.start(sc.start.input);
    ASSERT_TRUE(v0.ok()) << v0.reason;
    err0 += test::directionErrorDeg(v0, sc.start.truth) / n;
    for (const auto& f : sc.frames) t.step(f);
    const HomingVector v = t.current();
    ASSERT_TRUE(v.ok());
    const HomingTruth truth = homingTruth(sc.end, pose(0, 0, 0));
    err += test::directionErrorDeg(v, truth) / n;
    rel += std::abs(*v.relative_distance - truth.distance / sc.start.truth.distance) / n;
    head += test::angleErrorDeg(*v.heading_change, truth.heading_change) / n;
  }
  std::printf(
      "[ measured ] goedeme tracker, 0.2 deg noise: initial direction error %.2f deg; after 40 frames "
      "%.2f deg, relative distance error %.3f, heading error %.2f deg\n",
      err0, err, rel, head);
  // Measured 0.41 -> 0.149 deg, 0.0027 and 0.069 deg (homing_test, seeds 30-39, 2026-12-17);
  // margins of about 10 %.
  EXPECT_LT(err0, 0.45);
  EXPECT_LT(err, 0.5 * err0);  // tracking improves on the initial (RANSAC) vector
  EXPECT_LT(err, 0.165);
  EXPECT_LT(rel, 0.003);
  EXPECT_LT(head, 0.076);
}

TEST(GoedemeTracker, LostFeaturesAreDroppedAndTheMethodWrapsTheTracker) {
  const TrackScenario sc = trackScenario(31, 20);
  GoedemeTracker t;
  ASSERT_TRUE(t.start(sc.start.input).ok());
  const size_t mapped = t.map().ids().size();
  for (const auto& f : sc.frames) t.step(f);
  const HomingVector v = t.current();
  ASSERT_TRUE(v.ok());
  EXPECT_LE(t.map().ids().size(), mapped - 4);  // the first 5 matches (those mapped) are gone
  for (size_t i = 0; i < 5; ++i) EXPECT_FALSE(v.flags[i].has(MatchFlag::Used));
  HomingInput in = sc.start.input;
  in.track = sc.frames;
  const HomingVector m = GoedemeEkfMethod().compute(in);
  EXPECT_EQ(m.direction, v.direction);
  EXPECT_EQ(*m.relative_distance, *v.relative_distance);
  EXPECT_EQ(m.used, static_cast<int>(t.map().ids().size()));
}

}  // namespace
}  // namespace hl
