// The bon-fields experiment: Schroeter & Newman 2008 section 4.2's findings, loosely, over enough random
// layouts with a fixed seed (on a 0.5 m grid to stay fast; the field is the same function
// sampled more coarsely), identical output for any thread count, and the experiment's units
// (one setting each, as exact text) giving the whole run's files.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "experiments/bearing_only/bearing_only_fields.h"
#include "experiments/bearing_only/bearing_only_fields_report.h"
#include "experiments/bearing_only/bearing_only_fields_units.h"

namespace hl {
namespace {

using Rows = std::map<std::pair<std::string, double>, BearingOnlyRow>;  // (method, value) -> row

Rows run(const std::string& sweep, const std::vector<std::string>& methods, int trials, int search_trials = 0,
         double grid_step = 0.5, CompassReading reading = CompassReading::Variance) {
  BearingOnlyFieldsOptions o;
  o.sweeps = {sweep};
  o.compass_reading = reading;
  o.methods = methods;
  o.trials = trials;
  o.predsearch_trials = search_trials;
  o.sim.grid_step = grid_step;
  o.target.start_stride =
      std::max(1, static_cast<int>(std::lround(1.0 / grid_step)));  // starts 1 m apart, as on the full grid
  const BearingOnlyFieldsResult r = runBearingOnlyFields(o);
  Rows rows;
  for (const auto& row : r.rows) {
    EXPECT_TRUE(row.ideal_deg.has_value()) << row.method << " " << row.value;
    rows[{row.method, row.value}] = row;
  }
  std::printf("[ measured ] %s:\n%s", sweep.c_str(), bearingOnlyFieldsSummary(r).c_str());
  return rows;
}

double ideal(const Rows& r, const std::string& m, double v) { return r.at({m, v}).ideal_deg->mean; }
double target(const Rows& r, const std::string& m, double v) { return r.at({m, v}).target_m->median; }

const std::vector<std::string> kFast = {"alv", "grad-aw", "grad-nw", "grad-kw"};

TEST(BearingOnlyFields, WithoutErrorsAllMethodsLeadHome) {
  const Rows r = run("landmarks", kFast, 10);
  // Measured (this test): the worst method's mean difference to the ideal field is 22.48 deg
  // with 5 landmarks, 10.06 with 25 and 4.68 with 100 (grad-nw each time); every target within
  // 1 mm of home. The bounds allow 10 % more: well below 90, the fields are convex.
  const std::map<double, double> worst{{5.0, 22.48}, {25.0, 10.06}, {100.0, 4.68}};
  double lowest_return = 1.0;
  for (const auto& m : kFast)
    for (const auto& [n, bound] : worst) {
      EXPECT_LT(ideal(r, m, n), 1.1 * bound) << m << " " << n;
      EXPECT_LT(target(r, m, n), 0.005) << m << " " << n;  // the target is home
      lowest_return = std::min(lowest_return, r.at({m, n}).return_ratio);
    }
  std::printf("[ measured ] lowest return ratio %.4f\n", lowest_return);
  EXPECT_GT(lowest_return, 0.98);  // measured (this test): 0.9883
  // More landmarks, more alike fields (Fig. 3): pairwise differences shrink.
  for (const auto& m : kFast) EXPECT_LT(r.at({m, 100.0}).pair_deg->mean, r.at({m, 5.0}).pair_deg->mean) << m;
}

TEST(BearingOnlyFields, CompassNumbersReadAsVarianceOrSd) {
  BearingOnlySimOptions base;
  const auto variance = bearingOnlySweep("compass", base, CompassReading::Variance);
  const auto sd = bearingOnlySweep("compass", base, CompassReading::Sd);
  ASSERT_EQ(variance.size(), 7u);
  ASSERT_EQ(sd.size(), 7u);
  for (size_t k = 0; k < variance.size(); ++k) {
    EXPECT_EQ(variance[k].value, sd[k].value);  // the printed number either way
    EXPECT_NEAR(rad2deg(variance[k].sim.compass_sigma), std::sqrt(variance[k].value), 1e-12);
    EXPECT_NEAR(rad2deg(sd[k].sim.compass_sigma), sd[k].value, 1e-12);
    EXPECT_EQ(bearingOnlySettingKey(variance[k]), bearingOnlySettingKey(sd[k]));  // the same layouts: paired
  }
  EXPECT_EQ(variance[0].variable, "compass_variance_deg2");
  EXPECT_EQ(sd[0].variable, "compass_sd_deg");
  const auto both = bearingOnlySweep("wrong-compass10", base, CompassReading::Variance);
  EXPECT_NEAR(rad2deg(both.front().sim.compass_sigma), std::sqrt(10.0), 1e-12);
  EXPECT_NEAR(rad2deg(bearingOnlySweep("wrong-compass10", base, CompassReading::Sd).front().sim.compass_sigma), 10.0,
              1e-12);
  EXPECT_EQ(BearingOnlyFieldsOptions().compass_reading, CompassReading::Variance);  // the paper's wording
}

// Fig. 4-A's ordering holds at sd 10 and 16 degrees (the sd reading: under the variance
// reading the largest noise is 4 degrees, where the methods lie closer together).
TEST(BearingOnlyFields, WithCompassNoiseOnlineAlvIsBestAndGradientAwClose) {
  const Rows r = run("compass", kFast, 16, 0, 0.5, CompassReading::Sd);
  // Noise hurts everyone: measured (this test) 9.5 (alv) to 32.3 deg (grad-nw) worse at sd 16.
  for (const auto& m : kFast) EXPECT_GT(ideal(r, m, 16), ideal(r, m, 0) + 8.0) << m;
  for (double sd : {10.0, 16.0}) {
    for (const char* other : {"grad-nw", "grad-kw"}) {
      EXPECT_LT(ideal(r, "alv", sd), ideal(r, other, sd)) << other << " at " << sd;
      EXPECT_LT(ideal(r, "grad-aw", sd), ideal(r, other, sd)) << other << " at " << sd;  // "clearly inferior"
    }
    // "Almost as good": measured (this test) 1.23 (sd 10) and 1.32 (sd 16) times alv's.
    EXPECT_LT(ideal(r, "grad-aw", sd), 1.4 * ideal(r, "alv", sd)) << sd;
  }
}

TEST(BearingOnlyFields, WithWrongMatchesGradientNwAndPredSearchDegradeLeast) {
  const std::vector<std::string> methods = {"alv", "predsearch-abs", "grad-aw", "grad-nw", "grad-kw"};
  const Rows r = run("wrong", methods, 16, 6, /*grid_step=*/1.0);  // a 1 m grid: the 1-degree search is slow
  auto degradation = [&](const std::string& m) { return ideal(r, m, 40) - ideal(r, m, 0); };
  for (const char* robust : {"grad-nw", "predsearch-abs"})
    for (const char* fragile : {"alv", "grad-aw"}) {
      EXPECT_LT(degradation(robust), degradation(fragile)) << robust << " vs " << fragile;
      EXPECT_LT(target(r, robust, 40), target(r, fragile, 40)) << robust << " vs " << fragile;  // Fig. 5
    }
  for (const auto& m : methods) EXPECT_GT(target(r, m, 40), target(r, m, 0)) << m;
}

TEST(BearingOnlyFields, WithBothErrorsGradientNwStaysAheadOfGradientAw) {
  // Schroeter & Newman 2008 Fig. 4-C: Gradient-NW (and PredSearchEDA) ahead of the others. Here Gradient-NW
  // is clearly ahead of Gradient-AW, while Online-ALV stays level with it (reported, not tested).
  const Rows r = run("wrong-compass10", kFast, 12, 0, 0.5, CompassReading::Sd);
  for (double w : {30.0, 40.0, 50.0}) {
    EXPECT_LT(ideal(r, "grad-nw", w), ideal(r, "grad-aw", w)) << w;
    EXPECT_LT(target(r, "grad-nw", w), target(r, "grad-aw", w)) << w;
  }
  // Wrong matches still hurt: measured (this test) 11.6 (grad-nw) to 42.1 deg (grad-aw) worse at 40 %.
  for (const auto& m : kFast) EXPECT_GT(ideal(r, m, 40), ideal(r, m, 0) + 10.0) << m;
}

TEST(BearingOnlyFields, SameBytesForAnyThreadCount) {
  BearingOnlyFieldsOptions o;
  o.sweeps = {"wrong"};
  o.methods = {"alv", "predsearch", "grad-kw"};
  o.trials = 5;  // odd: the last layout has no pair
  o.predsearch_trials = 2;
  o.sim.grid_step = 1.0;
  o.timings = false;
  o.threads = 1;
  const BearingOnlyFieldsResult one = runBearingOnlyFields(o);
  o.threads = 2;
  const BearingOnlyFieldsResult two = runBearingOnlyFields(o);
  EXPECT_EQ(bearingOnlyFieldsCsv(one), bearingOnlyFieldsCsv(two));
  const BearingOnlyExample ex = bearingOnlyExample(o);
  const auto f1 = bearingOnlyFieldsFigures(one, ex), f2 = bearingOnlyFieldsFigures(two, ex);
  ASSERT_EQ(f1.size(), f2.size());
  for (size_t k = 0; k < f1.size(); ++k) EXPECT_EQ(f1[k].content, f2[k].content) << f1[k].name;
  for (const auto& row : one.rows) {
    EXPECT_EQ(row.trials, row.method == "predsearch" ? 2 : 5);
    EXPECT_EQ(row.pair_deg->n, row.method == "predsearch" ? 1u : 2u);
    EXPECT_EQ(row.seconds, 0.0);
  }
  // Another seed gives other layouts.
  o.seed = 7;
  EXPECT_NE(bearingOnlyFieldsCsv(runBearingOnlyFields(o)), bearingOnlyFieldsCsv(one));
}

// The files of a result, for byte comparisons.
std::vector<ExperimentFile> filesOf(const BearingOnlyFieldsResult& r) {
  std::vector<ExperimentFile> f = {
      {"csv", bearingOnlyFieldsCsv(r)}, {"json", bearingOnlyFieldsJson(r)}, {"summary", bearingOnlyFieldsSummary(r)}};
  for (auto& svg : bearingOnlyFieldsFigures(r, bearingOnlyExample(r.options))) f.push_back(std::move(svg));
  return f;
}

TEST(BearingOnlyFields, SettingsAloneGiveTheWholeRunThroughTheirText) {
  BearingOnlyFieldsOptions o;
  o.sweeps = {"landmarks", "compass"};
  o.methods = {"alv", "predsearch", "grad-nw"};
  o.trials = 3;
  o.predsearch_trials = 1;
  o.sim.grid_step = 1.0;
  o.timings = false;
  o.threads = 2;
  const BearingOnlyFieldsResult whole = runBearingOnlyFields(o);
  const auto settings = bearingOnlyFieldsSettings(o);
  ASSERT_EQ(settings.size(), 6u + 7u);
  ASSERT_EQ(whole.rows.size(), settings.size() * o.methods.size());
  EXPECT_EQ(bearingOnlyFieldsSettings(BearingOnlyFieldsOptions{}).size(), 29u);  // the default sweeps

  BearingOnlyFieldsOptions single = o;
  single.threads = 1;  // as a unit runs
  std::vector<std::string> texts;
  for (size_t u = 0; u < settings.size(); ++u) {
    const BearingOnlyFieldsResult one = runBearingOnlyFieldsSetting(single, u, {});
    ASSERT_EQ(one.rows.size(), o.methods.size());
    BearingOnlyFieldsResult slice;
    slice.rows.assign(whole.rows.begin() + static_cast<long>(u * o.methods.size()),
                      whole.rows.begin() + static_cast<long>((u + 1) * o.methods.size()));
    texts.push_back(bearingOnlyUnitText(one));
    EXPECT_EQ(texts.back(), bearingOnlyUnitText(slice)) << "setting " << u;
    EXPECT_EQ(one.rows.front().sweep, settings[u].sweep);
    EXPECT_EQ(one.rows.front().value, settings[u].value);
  }
  const BearingOnlyFieldsResult joined = parseBearingOnlyUnits(o, texts);
  const auto a = filesOf(whole), b = filesOf(joined);
  ASSERT_EQ(a.size(), b.size());
  for (size_t k = 0; k < a.size(); ++k) EXPECT_EQ(a[k].content, b[k].content) << a[k].name;
  EXPECT_THROW(runBearingOnlyFieldsSetting(o, settings.size()), std::invalid_argument);
}

TEST(BearingOnlyFields, UnitTextRoundTripsEveryValueExactly) {
  BearingOnlyFieldsOptions o;
  o.sweeps = {"compass"};
  o.methods = {"alv", "grad-kw"};
  const auto settings = bearingOnlyFieldsSettings(o);
  // Values no short decimal holds: times, thirds, tiny and huge numbers, a negative zero.
  std::vector<std::string> texts;
  std::vector<BearingOnlyRow> rows;
  double x = 1.0 / 3.0;
  for (size_t u = 0; u < settings.size(); ++u) {
    BearingOnlyFieldsResult one;
    one.seconds = 0.1 + 0.2 + static_cast<double>(u);
    for (const auto& m : o.methods) {
      BearingOnlyRow r;
      r.method = m;
      r.sweep = settings[u].sweep;
      r.variable = settings[u].variable;
      r.value = settings[u].value;
      r.trials = 7;
      x = std::nextafter(x * 1.7, 10.0);
      r.ideal_deg = Summary{3, x, x / 7, -0.0, 1e-300, 2.2250738585072014e-308, 1.7976931348623157e308};
      if (u % 2 == 0) r.pair_deg = Summary{1, x * 3, 0.0, x * 3, x * 3, x * 3, x * 3};
      r.return_ratio = 2.0 / 3.0;
      r.failed_share = x / 1e9;
      r.seconds = x * 1e-7;
      r.vectors = 1234567890123LL;
      one.rows.push_back(r);
      rows.push_back(r);
    }
    texts.push_back(bearingOnlyUnitText(one));
  }
  const BearingOnlyFieldsResult back = parseBearingOnlyUnits(o, texts);
  ASSERT_EQ(back.rows.size(), rows.size());
  auto same = [](const std::optional<Summary>& a, const std::optional<Summary>& b) {
    if (a.has_value() != b.has_value()) return false;
    if (!a) return true;
    return a->n == b->n && a->mean == b->mean && a->sd == b->sd && a->median == b->median && a->p90 == b->p90 &&
           a->min == b->min && a->max == b->max && std::signbit(a->median) == std::signbit(b->median);
  };
  for (size_t k = 0; k < rows.size(); ++k) {
    const BearingOnlyRow &a = rows[k], &b = back.rows[k];
    EXPECT_EQ(a.method, b.method);
    EXPECT_EQ(a.trials, b.trials);
    EXPECT_TRUE(same(a.ideal_deg, b.ideal_deg)) << k;
    EXPECT_TRUE(same(a.pair_deg, b.pair_deg)) << k;
    EXPECT_FALSE(b.target_m.has_value());
    EXPECT_EQ(a.return_ratio, b.return_ratio);
    EXPECT_EQ(a.failed_share, b.failed_share);
    EXPECT_EQ(a.seconds, b.seconds);
    EXPECT_EQ(a.vectors, b.vectors);
  }
  double seconds = 0.0;  // summed over the units, in unit order
  for (size_t u = 0; u < settings.size(); ++u) seconds += 0.1 + 0.2 + static_cast<double>(u);
  EXPECT_EQ(back.seconds, seconds);

  // Texts that are not one per setting, rows out of order, a bad number: named errors.
  auto error = [&](const std::vector<std::string>& t) {
    try {
      parseBearingOnlyUnits(o, t);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error({texts.begin(), texts.end() - 1}).find("6 units given for 7 settings"), std::string::npos);
  std::vector<std::string> bad = texts;
  const size_t cut = bad[2].find('\n') + 1;
  bad[2] = bad[2].substr(cut) + bad[2].substr(0, cut);  // grad-kw before alv
  EXPECT_NE(error(bad).find("unit 2: "), std::string::npos) << error(bad);
  EXPECT_NE(error(bad).find("expected alv"), std::string::npos) << error(bad);
  bad = texts;
  bad[1].replace(bad[1].find(",7,") + 3, 1, "x");  // ideal_n (value 2, trials 7, ideal_n 3)
  EXPECT_NE(error(bad).find("unit 1: "), std::string::npos) << error(bad);
  EXPECT_NE(error(bad).find("ideal_n"), std::string::npos) << error(bad);
  bad = texts;
  bad[4] = texts[5];  // another setting's rows
  EXPECT_NE(error(bad).find("unit 4: "), std::string::npos) << error(bad);
}

TEST(BearingOnlyFields, RejectsBadOptionsAndStopsWhenCancelled) {
  BearingOnlyFieldsOptions o;
  o.methods = {"alv", "hsv"};
  EXPECT_NE(o.check().find("hsv"), std::string::npos);
  EXPECT_THROW(runBearingOnlyFields(o), std::invalid_argument);
  o.methods = {"alv"};
  o.sweeps = {"tilt"};
  EXPECT_NE(o.check().find("tilt"), std::string::npos);
  o.sweeps = {"compass"};
  o.trials = 0;
  EXPECT_NE(o.check().find("trials"), std::string::npos);
  o.trials = 2;
  CancelFlag stop{true};
  EXPECT_THROW(runBearingOnlyFields(o, JobContext(&stop, {})), Cancelled);
  // Cancelled while running (from the first progress report): stops, returns nothing.
  CancelFlag later{false};
  int reports = 0;
  o.trials = 40;
  o.sim.grid_step = 1.0;
  const JobContext ctx(&later, [&](double, std::string_view) {
    ++reports;
    later = true;
  });
  EXPECT_THROW(runBearingOnlyFields(o, ctx), Cancelled);
  EXPECT_LT(reports, 7 * 20);  // not every task ran
}

}  // namespace
}  // namespace hl
