// Number text, the SVG writer and plots, the experiment registry's argument access and the
// atomic writing of experiment outputs.
#include <gtest/gtest.h>

#include <clocale>
#include <filesystem>

#include "eval/experiments.h"
#include "util/number_format.h"
#include "eval/plots.h"
#include "eval/svg.h"
#include "testing.h"

namespace hl {
namespace {

size_t count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

TEST(NumberFormat, FixedAndShortAreLocaleFree) {
  EXPECT_EQ(formatFixed(3.14159, 2), "3.14");
  EXPECT_EQ(formatFixed(-0.001, 2), "0.00");
  EXPECT_EQ(formatFixed(-1.5, 1), "-1.5");
  EXPECT_EQ(formatFixed(2.0, 0), "2");
  EXPECT_EQ(formatShort(0.25), "0.25");
  EXPECT_EQ(formatShort(10.0), "10");
  EXPECT_EQ(formatShort(-0.0), "0");
  EXPECT_THROW(formatFixed(NAN, 2), std::invalid_argument);
  if (std::setlocale(LC_NUMERIC, "de_DE.UTF-8")) {  // where installed: a decimal-comma locale
    EXPECT_EQ(formatFixed(1.5, 1), "1.5");
    std::setlocale(LC_NUMERIC, "C");
  }
}

TEST(Svg, WritesElementsAndEscapesText) {
  SvgWriter svg(200, 100);
  svg.rect(0, 0, 200, 100, fillStyle("#ffffff"));
  SvgStyle dashed = strokeStyle("#ff0000", 2);
  dashed.dash = "4 2";
  svg.line(1, 2, 3.456, 4, dashed);
  svg.beginGroup(10, 20);
  svg.circle(5, 5, 2, fillStyle("#00ff00"));
  svg.text(50, 50, "a < b & \"c\"", textStyle(10, SvgAnchor::Middle));
  EXPECT_THROW(svg.str(), std::logic_error);  // group still open
  svg.endGroup();
  EXPECT_THROW(svg.endGroup(), std::logic_error);
  const std::string s = svg.str();
  EXPECT_EQ(s.rfind("<?xml", 0), 0u);
  EXPECT_NE(s.find("width=\"200\" height=\"100\""), std::string::npos);
  EXPECT_NE(s.find("x2=\"3.46\""), std::string::npos);
  EXPECT_NE(s.find("stroke-dasharray=\"4 2\""), std::string::npos);
  EXPECT_NE(s.find("a &lt; b &amp; &quot;c&quot;"), std::string::npos);
  EXPECT_NE(s.find("translate(10 20)"), std::string::npos);
  EXPECT_EQ(count(s, "<g "), count(s, "</g>"));
  EXPECT_THROW(SvgWriter(0, 10), std::invalid_argument);
  EXPECT_THROW(svg.line(0, 0, NAN, 1, {}), std::invalid_argument);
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

TEST(Experiments, RegistryAndArguments) {
  const Experiment* e = findExperiment("bon-fields");
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(findExperiment("nope"), nullptr);
  EXPECT_NE(experimentNames().find("bon-fields"), std::string::npos);
  ExperimentArgs a = defaultArgs(*e);
  EXPECT_EQ(a.integer("trials", 1, 1000000), 400);
  EXPECT_FALSE(a.flag("no-timings"));
  a.values["trials"] = "x";
  EXPECT_THROW(a.integer("trials", 1, 10), std::invalid_argument);
  a.values["trials"] = "11";
  try {
    a.integer("trials", 1, 10);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& ex) {
    EXPECT_NE(std::string(ex.what()).find("--trials"), std::string::npos);
  }
  a.values["methods"] = "alv, grad-nw";
  EXPECT_EQ(a.list("methods"), (std::vector<std::string>{"alv", "grad-nw"}));
  a.values["methods"] = "alv,,grad-nw";
  EXPECT_THROW(a.list("methods"), std::invalid_argument);
  EXPECT_THROW(a.text("undeclared"), std::invalid_argument);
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
