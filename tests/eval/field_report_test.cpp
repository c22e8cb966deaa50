// Field reports (eval/field_report.h) on hand-made fields over small synthetic grids, where
// the AAE and the return ratio can be worked out by hand: CSV round trip, summaries, shard
// order, JSON and table (the plots: field_plot_test.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <regex>

#include <nlohmann/json.hpp>

#include "eval/field_report.h"
#include "field_rows.h"
#include "geometry/angles.h"
#include "util/errors.h"
#include "util/statistics.h"

namespace hl {
namespace {

using namespace test;  // gridDataset, makeRows, none, sameRow (field_rows.h)

TEST(FieldCsv, RoundTripIsExact) {
  const Dataset ds = gridDataset(4, 3);
  auto rows = makeRows(ds, "g_1_1", "alv", [](GridCell c) -> std::optional<double> {
    if (c.i == 3 && c.j == 0) return std::nullopt;
    return 0.123456789 * (c.i - 2 * c.j);
  });
  rows[2].home = "odd, \"quoted\" id";
  rows[3].method_seconds = 1.0 / 3.0;
  rows[1].heading_change = -0.3;  // a compass estimate and its error (psi)
  rows[1].compass_error = 0.25;
  const std::string csv = fieldRowsCsv(rows);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "pair,home,current,i,j,x_m,y_m,method,status,kept,used,direction_deg,truth_deg,error_deg,"
            "heading_change_deg,compass_error_deg,method_ms,match_ms");
  const auto back = parseFieldRowsCsv(csv, "f.csv");
  ASSERT_EQ(back.size(), rows.size());
  for (size_t k = 0; k < rows.size(); ++k) {
    SCOPED_TRACE(k);
    EXPECT_EQ(back[k].home, rows[k].home);
    EXPECT_EQ(back[k].status, rows[k].status);
    EXPECT_EQ(back[k].direction.has_value(), rows[k].direction.has_value());
    if (rows[k].direction) {
      EXPECT_NEAR(*back[k].direction, *rows[k].direction, deg2rad(1e-6));
    }
    EXPECT_NEAR(back[k].method_seconds, rows[k].method_seconds, 1e-6);
    EXPECT_EQ(back[k].compass_error.has_value(), k == 1);
  }
  EXPECT_NEAR(*back[1].heading_change, -0.3, 1e-8);
  EXPECT_NEAR(*back[1].compass_error, 0.25, 1e-8);
  EXPECT_EQ(back[3].status, HomingStatus::TooFewMatches);  // cell (3, 0)
  EXPECT_FALSE(back[3].direction.has_value());
  // Text that this wrote reads back to itself, bit for bit.
  EXPECT_EQ(fieldRowsCsv(back), csv);
  const auto again = parseFieldRowsCsv(fieldRowsCsv(back), "f.csv");
  for (size_t k = 0; k < back.size(); ++k) EXPECT_TRUE(sameRow(again[k], back[k])) << k;
}

TEST(FieldCsv, ErrorsNameFileLineAndColumn) {
  const Dataset ds = gridDataset(3, 1);
  const std::string csv = fieldRowsCsv(makeRows(ds, "g_0_0", "alv", none));
  auto error = [](const std::string& text) -> std::string {
    try {
      parseFieldRowsCsv(text, "shard.csv");
    } catch (const DatasetError& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_NE(error("pair,home\n1,a\n").find("shard.csv:1: current: missing column"), std::string::npos);
  std::string bad = csv;
  bad.replace(bad.find(",ok,"), 4, ",fine,");
  EXPECT_NE(error(bad).find("shard.csv:2: status"), std::string::npos) << error(bad);
  bad = csv;
  bad.replace(bad.find(",ok,"), 4, ",degenerate,");  // a direction without success
  EXPECT_NE(error(bad).find("shard.csv:2: direction_deg"), std::string::npos) << error(bad);
  bad = csv;
  bad.replace(bad.rfind(",40,"), 4, ",x,");
  EXPECT_NE(error(bad).find("shard.csv:3: kept"), std::string::npos) << error(bad);
  EXPECT_EQ(parseFieldRowsCsv(csv, "ok.csv").size(), 2u);
  // A compass error without its estimate, and an estimate on a failed row.
  auto rows = makeRows(ds, "g_0_0", "alv", none);
  rows[0].heading_change = 0.1;
  bad = fieldRowsCsv(rows);
  EXPECT_NE(error(bad).find("shard.csv:2: compass_error_deg"), std::string::npos) << error(bad);
  rows[0].compass_error = 0.1;
  rows[0].status = HomingStatus::Degenerate;
  rows[0].direction.reset();
  rows[0].error.reset();
  bad = fieldRowsCsv(rows);
  EXPECT_NE(error(bad).find("shard.csv:2: heading_change_deg"), std::string::npos) << error(bad);
}

TEST(FieldSummary, IdealFieldHasNoErrorAndAlwaysReturns) {
  const Dataset ds = gridDataset(5, 5);
  const auto sums = summarizeField(makeRows(ds, "g_2_2", "alv", none), ds, {});
  ASSERT_EQ(sums.size(), 1u);
  EXPECT_EQ(sums[0].cells, 24);
  EXPECT_EQ(sums[0].failed, 0);
  EXPECT_NEAR(*sums[0].aae_mean, 0.0, 1e-12);
  EXPECT_NEAR(*sums[0].aae_p90, 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(*sums[0].return_ratio, 1.0);
  EXPECT_EQ(sums[0].catchment_cells, 24);  // the catchment area: every cell, 1 m x 1 m each
  EXPECT_DOUBLE_EQ(sums[0].catchment_m2, 24.0);
  EXPECT_NEAR(sums[0].mean_method_seconds, 0.002, 1e-15);
}

TEST(FieldSummary, ReversedFieldReturnsOnlyFromWithinTheRadius) {
  const Dataset ds = gridDataset(5, 5);
  const auto sums = summarizeField(makeRows(ds, "g_2_2", "alv", [](GridCell) { return std::optional(kPi); }), ds, {});
  EXPECT_NEAR(rad2deg(*sums[0].aae_mean), 180.0, 1e-9);
  EXPECT_NEAR(rad2deg(*sums[0].aae_median), 180.0, 1e-9);
  // Default radius 1.5 m: the 8 neighbours (1 and 1.41 m away) start inside it.
  EXPECT_DOUBLE_EQ(*sums[0].return_ratio, 8.0 / 24.0);
  EXPECT_EQ(sums[0].catchment_cells, 8);
  EXPECT_DOUBLE_EQ(sums[0].catchment_m2, 8.0);
  ReturnRatioOptions small;
  small.radius = 0.5;
  EXPECT_DOUBLE_EQ(
      *summarizeField(makeRows(ds, "g_2_2", "alv", [](GridCell) { return std::optional(kPi); }), ds, small)[0]
           .return_ratio,
      0.0);
}

TEST(FieldSummary, KnownErrors) {
  const Dataset ds = gridDataset(5, 5);
  // Cell k (table order, home left out) errs by k degrees, alternately left and right.
  int k = 0;
  auto rows = makeRows(ds, "g_2_2", "grad-nw", [&](GridCell) {
    const double e = deg2rad(k);
    return std::optional((k++ % 2 ? -1.0 : 1.0) * e);
  });
  const auto s = summarizeField(rows, ds, {})[0];
  EXPECT_NEAR(rad2deg(*s.aae_mean), 11.5, 1e-9);    // mean of 0..23
  EXPECT_NEAR(rad2deg(*s.aae_median), 11.5, 1e-9);  // between 11 and 12
  EXPECT_NEAR(rad2deg(*s.aae_p90), 20.7, 1e-9);     // 0.9 * 23 (linear interpolation)
  EXPECT_DOUBLE_EQ(*s.return_ratio, 1.0);           // errors up to 23 degrees: every walk gets home
  EXPECT_FALSE(s.compass_mean);                     // no row estimates a heading change
  // psi over the rows that have one: 2, 4 and 9 degrees.
  for (size_t r = 0; r < 3; ++r) {
    rows[r].heading_change = 0.0;
    rows[r].compass_error = deg2rad(r == 2 ? 9.0 : 2.0 * static_cast<double>(r + 1));
  }
  const auto c = summarizeField(rows, ds, {})[0];
  EXPECT_NEAR(rad2deg(*c.compass_mean), 5.0, 1e-9);
  EXPECT_NEAR(rad2deg(*c.compass_median), 4.0, 1e-9);
  EXPECT_NE(fieldTable({c}, false, true).find("compass_deg"), std::string::npos);
  EXPECT_NE(fieldTable({c}, false, true).find("5.0"), std::string::npos);
  const auto j = nlohmann::json::parse(fieldJson({c}, ds, "{}"));
  EXPECT_NEAR(j["summaries"][0]["compass_error_mean_deg"].get<double>(), 5.0, 1e-9);
}

// A 7 x 1 corridor with home in the middle: walks are easy to follow by hand.
TEST(FieldSummary, ReturnRatioWalks) {
  const Dataset ds = gridDataset(7, 1);
  auto failAt1 = [](GridCell c) -> std::optional<double> {
    if (c.i == 1) return std::nullopt;
    return 0.0;
  };
  // Starts 0 (walks into the failed cell 1), 1 (failed, 2 m out) are lost; 2 and 4 start
  // within 1.5 m; 5 and 6 walk in.
  auto s = summarizeField(makeRows(ds, "g_3_0", "alv", failAt1), ds, {})[0];
  EXPECT_EQ(s.failed, 1);
  EXPECT_EQ(s.cells, 6);
  EXPECT_DOUBLE_EQ(*s.return_ratio, 4.0 / 6.0);
  // A failed start next to home does not count, though walks through it do (they are
  // within 1.5 m of home when they get there).
  s = summarizeField(makeRows(ds, "g_3_0", "alv",
                              [](GridCell c) -> std::optional<double> {
                                if (c.i == 2) return std::nullopt;
                                return 0.0;
                              }),
                     ds, {})[0];
  EXPECT_DOUBLE_EQ(*s.return_ratio, 5.0 / 6.0);
  // One step only: 0 and 6 stay 2 m out; 1 and 5 step to 1 m.
  ReturnRatioOptions one;
  one.max_steps = 1;
  s = summarizeField(makeRows(ds, "g_3_0", "alv", none), ds, one)[0];
  EXPECT_DOUBLE_EQ(*s.return_ratio, 4.0 / 6.0);
  // A 3 m step from cell 0 lands on home.
  ReturnRatioOptions long_step = one;
  long_step.step = 3.0;
  s = summarizeField(makeRows(ds, "g_3_0", "alv", none), ds, long_step)[0];
  EXPECT_DOUBLE_EQ(*s.return_ratio, 1.0);
  ReturnRatioOptions bad;
  bad.step = -1;
  EXPECT_NE(bad.check().find("step"), std::string::npos);
  EXPECT_THROW(summarizeField(makeRows(ds, "g_3_0", "alv", none), ds, bad), std::invalid_argument);
}

TEST(FieldSummary, AllFailedHasNoAae) {
  const Dataset ds = gridDataset(3, 1);
  const auto s = summarizeField(
      makeRows(ds, "g_0_0", "rigid", [](GridCell) -> std::optional<double> { return std::nullopt; }), ds, {})[0];
  EXPECT_EQ(s.failed, 2);
  EXPECT_FALSE(s.aae_mean.has_value());
  EXPECT_DOUBLE_EQ(*s.return_ratio, 0.0);  // g_1_0 starts within 1.5 m, but without a vector
}

TEST(FieldSummary, ShardRowsInAnyOrderGiveTheWholeRun) {
  const Dataset ds = gridDataset(4, 4);
  // Two homes x two methods, pairs numbered as computeGridField does: home-major.
  std::vector<FieldRow> all;
  int n = 0;
  auto noisy = [&](GridCell c) { return std::optional(deg2rad(((n++ * 37) % 50) - 25.0 + c.i)); };
  for (const std::string home : {"g_1_1", "g_3_2"}) {
    const long long base = home == "g_1_1" ? 0 : 15;
    auto a = makeRows(ds, home, "alv", noisy, base), b = makeRows(ds, home, "grad-aw", noisy, base);
    for (size_t k = 0; k < a.size(); ++k) {
      all.push_back(a[k]);
      all.push_back(b[k]);
    }
  }
  std::vector<FieldRow> odd, even;
  for (const auto& r : all) (r.pair % 2 ? odd : even).push_back(r);
  std::vector<FieldRow> shuffled = odd;  // shard 2/2 first
  shuffled.insert(shuffled.end(), even.begin(), even.end());
  const auto want = summarizeField(all, ds, {}), got = summarizeField(shuffled, ds, {});
  ASSERT_EQ(got.size(), 4u);
  EXPECT_EQ(want[0].home, "g_1_1");
  EXPECT_EQ(want[1].method, "grad-aw");
  for (size_t k = 0; k < want.size(); ++k) {
    EXPECT_EQ(got[k].home, want[k].home);
    EXPECT_EQ(got[k].method, want[k].method);
    EXPECT_EQ(got[k].aae_mean, want[k].aae_mean);  // bit-identical: same order of summation
    EXPECT_EQ(got[k].aae_p90, want[k].aae_p90);
    EXPECT_EQ(got[k].return_ratio, want[k].return_ratio);
  }
  shuffled.push_back(all[3]);  // a shard given twice
  try {
    summarizeField(shuffled, ds, {});
    FAIL() << "expected invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("twice"), std::string::npos) << e.what();
  }
}

TEST(FieldSummary, BadRowsAndDatasets) {
  const Dataset ds = gridDataset(3, 3);
  auto rows = makeRows(ds, "g_1_1", "alv", none);
  Dataset no_grid = ds;
  no_grid.grid.reset();
  EXPECT_THROW(summarizeField(rows, no_grid, {}), DatasetError);
  auto stranger = rows;
  stranger[0].home = "elsewhere";
  EXPECT_THROW(summarizeField(stranger, ds, {}), std::invalid_argument);
  auto outside = rows;
  outside[0].cell = {5, 0};
  EXPECT_THROW(summarizeField(outside, ds, {}), std::invalid_argument);
}

TEST(FieldOf, DirectionsAtTheirCells) {
  const Dataset ds = gridDataset(3, 2);
  const auto rows = makeRows(ds, "g_0_0", "alv", [](GridCell c) -> std::optional<double> {
    if (c.i == 2 && c.j == 1) return std::nullopt;
    return 0.0;
  });
  const VectorField f = fieldOf(rows, ds, "g_0_0", "alv");
  ASSERT_EQ(f.cells(), 6u);
  EXPECT_FALSE(f.at(0, 0).has_value());  // home
  EXPECT_FALSE(f.at(2, 1).has_value());  // failed
  EXPECT_NEAR(*f.at(1, 0), kPi, 1e-12);  // (1, 0) looks back along -x to home
  EXPECT_NEAR(*f.at(0, 1), -kPi / 2, 1e-12);
  EXPECT_FALSE(fieldOf(rows, ds, "g_0_0", "other").at(1, 0).has_value());
}

TEST(FieldJson, SummariesAndOptions) {
  const Dataset ds = gridDataset(3, 1);
  auto rows = makeRows(ds, "g_0_0", "alv", none);
  const auto failed = makeRows(ds, "g_0_0", "rigid", [](GridCell) -> std::optional<double> { return std::nullopt; });
  rows.insert(rows.end(), failed.begin(), failed.end());
  const auto j = nlohmann::json::parse(fieldJson(summarizeField(rows, ds, {}), ds, R"({"homes": ["g_0_0"], "x": 1})"));
  EXPECT_EQ(j["dataset"], "synthetic");
  EXPECT_EQ(j["options"]["x"], 1);
  ASSERT_EQ(j["summaries"].size(), 2u);
  EXPECT_EQ(j["summaries"][0]["method"], "alv");
  EXPECT_NEAR(j["summaries"][0]["aae_mean_deg"].get<double>(), 0.0, 1e-9);
  EXPECT_EQ(j["summaries"][0]["cells"], 2);
  EXPECT_TRUE(j["summaries"][1]["aae_mean_deg"].is_null());
  EXPECT_EQ(j["summaries"][1]["failed"], 2);
  EXPECT_NE(j["program"].get<std::string>().find("hominglab-cli"), std::string::npos);
  EXPECT_THROW(fieldJson({}, ds, "{not json"), std::invalid_argument);
}

TEST(FieldTable, OneLinePerSummary) {
  const Dataset ds = gridDataset(3, 3);
  auto rows = makeRows(ds, "g_1_1", "alv", [](GridCell) { return std::optional(deg2rad(10.0)); });
  const auto failed = makeRows(ds, "g_1_1", "rigid", [](GridCell) -> std::optional<double> { return std::nullopt; });
  rows.insert(rows.end(), failed.begin(), failed.end());
  const std::string t = fieldTable(summarizeField(rows, ds, {}));
  EXPECT_EQ(std::count(t.begin(), t.end(), '\n'), 3);
  EXPECT_NE(t.find("return_ratio"), std::string::npos);
  EXPECT_NE(t.find("10.0"), std::string::npos);  // AAE of alv
  EXPECT_NE(t.find("rigid"), std::string::npos);
  EXPECT_NE(t.find(" - "), std::string::npos);  // rigid has no AAE
  EXPECT_EQ(t.find("catchment"), std::string::npos);
  const std::string c = fieldTable(summarizeField(rows, ds, {}), true);
  EXPECT_NE(c.find("catchment_cells  catchment_m2"), std::string::npos);
  EXPECT_NE(c.find("   8          8.00"), std::string::npos) << c;  // alv: every cell returns
  EXPECT_NE(c.find("   0          0.00"), std::string::npos) << c;  // rigid: none
}

}  // namespace
}  // namespace hl
