// Vector fields, eq. 5 and the implied target on hand-made fields with known answers.
#include <gtest/gtest.h>

#include <cmath>

#include "eval/implied_target.h"
#include "eval/vector_field.h"
#include "geometry/angles.h"

namespace hl {
namespace {

GridLayout grid(int n, double step) {
  GridLayout g;
  g.nx = g.ny = n;
  g.spacing = {step, step};
  g.origin = {-0.5 * (n - 1) * step, -0.5 * (n - 1) * step};
  return g;
}

// Every vector rotated by `angle` from the ideal one.
VectorField rotated(const VectorField& f, double angle) {
  VectorField r = f;
  for (auto& d : r.direction)
    if (d) d = wrap(*d + angle);
  return r;
}

TEST(VectorField, IdealFieldPointsHomeAndSkipsHome) {
  const GridLayout g = grid(5, 1.0);
  const VectorField f = idealField(g, {0, 0});
  EXPECT_FALSE(f.at(2, 2).has_value());       // home
  EXPECT_NEAR(*f.at(0, 2), 0.0, 1e-12);       // west of home: points +X
  EXPECT_NEAR(*f.at(2, 4), -kPi / 2, 1e-12);  // north: points -Y
  EXPECT_NEAR(*f.at(4, 4), wrap(-3 * kPi / 4), 1e-12);
  EXPECT_EQ(f.cells(), 25u);
}

TEST(VectorField, DifferenceIsTheMeanAbsoluteWrappedAngle) {
  const GridLayout g = grid(11, 0.2);
  const VectorField ideal = idealField(g, {0, 0});
  EXPECT_NEAR(*fieldDifference(ideal, ideal), 0.0, 1e-15);
  EXPECT_NEAR(*fieldDifference(ideal, rotated(ideal, deg2rad(30))), deg2rad(30), 1e-12);
  EXPECT_NEAR(*fieldDifference(rotated(ideal, deg2rad(-170)), ideal), deg2rad(170), 1e-12);
  // Opposite vectors count 180 degrees (the printed arctan(vy / vx) would call them equal).
  EXPECT_NEAR(*fieldDifference(ideal, rotated(ideal, kPi)), kPi, 1e-12);
  // Half the cells 90 deg off, the others exact: 45 deg.
  VectorField half = ideal;
  int changed = 0, defined = 0;
  for (size_t k = 0; k < half.cells(); ++k) {
    if (!half.direction[k]) continue;
    if (defined++ % 2 == 0) {
      half.direction[k] = wrap(*half.direction[k] + kPi / 2);
      ++changed;
    }
  }
  EXPECT_NEAR(*fieldDifference(half, ideal), kPi / 2 * changed / defined, 1e-12);
  // Cells without a direction in either field are left out.
  VectorField sparse = emptyField(g);
  EXPECT_FALSE(fieldDifference(sparse, ideal).has_value());
  sparse.direction[0] = wrap(*ideal.direction[0] + 0.5);
  EXPECT_NEAR(*fieldDifference(sparse, ideal), 0.5, 1e-12);
  EXPECT_EQ(cellDifferences(sparse, ideal).size(), 1u);
  EXPECT_THROW(fieldDifference(ideal, idealField(grid(9, 0.2), {0, 0})), std::invalid_argument);
}

TEST(VectorField, SamplingInterpolatesAndStaysInside) {
  const GridLayout g = grid(3, 1.0);
  VectorField f = emptyField(g);
  for (auto& d : f.direction) d = 0.0;  // all +X
  f.direction[f.index(1, 1)] = kPi / 2;
  const auto mid = sampleField(f, {-0.5, 0});  // between (0, 1) = +X and (1, 1) = +Y
  ASSERT_TRUE(mid.has_value());
  EXPECT_NEAR(mid->x(), 0.5, 1e-12);
  EXPECT_NEAR(mid->y(), 0.5, 1e-12);
  EXPECT_NEAR(sampleField(f, {1.0, 1.0})->x(), 1.0, 1e-12);  // the corner cell itself
  EXPECT_FALSE(sampleField(f, {1.01, 0}).has_value());
  EXPECT_FALSE(sampleField(f, {0, -1.2}).has_value());
}

TEST(ImpliedTarget, IdealFieldLeadsHomeFromEveryStart) {
  const GridLayout g = grid(51, 0.2);
  ImpliedTargetOptions o;
  const auto t = impliedTarget(idealField(g, {0, 0}), {0, 0}, o);
  ASSERT_TRUE(t.has_value());
  EXPECT_EQ(t->ends.size(), 11u * 11u - 1u);  // every 5th cell, home excluded
  EXPECT_LT(t->distance, 0.01);
  EXPECT_DOUBLE_EQ(t->return_ratio, 1.0);
  for (const auto& e : t->ends) EXPECT_LT(e.norm(), 0.05);
}

TEST(ImpliedTarget, FindsAnOffsetSinkAndReportsItsDistance) {
  const GridLayout g = grid(51, 0.2);
  const Eigen::Vector2d sink(1.3, -0.7);
  VectorField f = idealField(g, sink);  // home at the origin, the field's sink elsewhere
  ImpliedTargetOptions o;
  const auto t = impliedTarget(f, {0, 0}, o);
  ASSERT_TRUE(t.has_value());
  EXPECT_LT((t->target - sink).norm(), 0.1);
  EXPECT_NEAR(t->distance, sink.norm(), 0.1);
  EXPECT_DOUBLE_EQ(t->return_ratio, 0.0);  // 1.48 m from home > 0.5 m
  o.return_radius = 2.0;
  EXPECT_DOUBLE_EQ(impliedTarget(f, {0, 0}, o)->return_ratio, 1.0);
}

TEST(ImpliedTarget, AFieldPointingAwayEndsAtTheBorder) {
  const GridLayout g = grid(21, 0.2);
  const VectorField away = rotated(idealField(g, {0, 0}), kPi);
  ImpliedTargetOptions o;
  o.start_stride = 10;
  const Eigen::Vector2d end = followField(away, g.position({15, 10}), o);  // starts 1 m east of home
  EXPECT_NEAR(end.x(), 2.0, 0.06);
  EXPECT_NEAR(end.y(), 0.0, 1e-9);
  EXPECT_FALSE(impliedTarget(emptyField(g), {0, 0}, o).has_value());
  o.min_step = 2 * o.step;
  EXPECT_THROW(impliedTarget(away, {0, 0}, o), std::invalid_argument);
}

}  // namespace
}  // namespace hl
