// Plots and the atomic writing of experiment outputs.
#include <gtest/gtest.h>

#include <filesystem>

#include "eval/experiment_output.h"
#include "eval/plots.h"
#include "testing.h"

namespace hl {
namespace {

size_t count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

TEST(Plots, LinePlotHasOneLinePerSeriesAndErrorBars) {
  LinePlot p;
  p.title = "t";
  p.x_label = "x";
  p.y_label = "y";
  p.y_min = 0;  // fixed axes: the same grid lines with and without error bars
  p.y_max = 4;
  p.series.push_back({"first", {0, 1, 2}, {1, 2, 3}, {0.5, 0.5, 0.5}});
  p.series.push_back({"second", {0, 1, 2}, {3, 2, 1}, {}});
  const std::string s = linePlotsSvg({p, p}, 2);
  EXPECT_EQ(count(s, "<polyline"), 4u);      // 2 panels x 2 series
  EXPECT_EQ(count(s, ">first</text>"), 2u);  // legend
  EXPECT_EQ(count(s, "<circle"), 12u);       // markers
  LinePlot no_bars = p;
  no_bars.series[0].error.clear();
  EXPECT_EQ(count(s, "<line") - count(linePlotsSvg({no_bars, no_bars}, 2), "<line"), 2u * 9u);  // 3 lines a bar
  EXPECT_EQ(s, linePlotsSvg({p, p}, 2));                                                        // deterministic
  LinePlot bad = p;
  bad.series[0].y.pop_back();
  EXPECT_THROW(linePlotsSvg({bad}, 1), std::invalid_argument);
}

TEST(Plots, QuiverDrawsAnArrowPerShownCellAndMarksPoints) {
  GridLayout g;
  g.nx = g.ny = 5;
  g.spacing = {1, 1};
  g.origin = {-2, -2};
  QuiverPlot q;
  q.field = idealField(g, {0, 0});
  q.points = {{3, 3}, {-3, 1}};
  q.marked = {false, true};
  q.home = Eigen::Vector2d(0, 0);
  const std::string s = quiverPlotsSvg({q}, 1);
  EXPECT_EQ(count(s, "<polygon"), 24u);           // 25 cells minus home: arrow heads
  EXPECT_EQ(count(s, "stroke=\"#d62728\""), 1u);  // one square for the marked point
  q.stride = 2;
  EXPECT_EQ(count(quiverPlotsSvg({q}, 1), "<polygon"), 8u);  // 3 x 3 cells minus home
  q.marked = {true};
  EXPECT_THROW(quiverPlotsSvg({q}, 1), std::invalid_argument);
}

TEST(ExperimentOutput, WritesEveryFileAndRejectsBadNames) {
  test::TempDir tmp;
  const auto dir = tmp.path() / "a" / "b";
  writeExperimentOutput(dir, {{{"x.csv", "1,2\n"}, {"y.svg", "<svg/>"}}, "summary"});
  EXPECT_EQ(test::readText(dir / "x.csv"), "1,2\n");
  EXPECT_EQ(test::readText(dir / "y.svg"), "<svg/>");
  const auto other = tmp.path() / "c";
  EXPECT_THROW(writeExperimentOutput(other, {{{"ok.csv", ""}, {"../evil", ""}}, ""}), std::invalid_argument);
  EXPECT_THROW(writeExperimentOutput(other, {{{"a.csv", ""}, {"a.csv", ""}}, ""}), std::invalid_argument);
  EXPECT_FALSE(std::filesystem::exists(other));  // names are checked before anything is written
}

}  // namespace
}  // namespace hl
