// Field plots (eval/field_report.h): the error colours and the quiver plots, SVG and PNG, on
// hand-made fields over small synthetic grids.
#include <gtest/gtest.h>

#include <cmath>
#include <regex>

#include "eval/field_report.h"
#include "field_rows.h"
#include "geometry/angles.h"

namespace hl {
namespace {

using namespace test;  // gridDataset, makeRows, none (field_rows.h)

TEST(ErrorColour, GreenToYellowToRed) {
  const auto g = errorColour(0), y = errorColour(kPi / 2), r = errorColour(kPi);
  EXPECT_GT(g[1], g[0]);  // green
  EXPECT_GT(y[0], 150);   // yellow: red and green high, blue low
  EXPECT_GT(y[1], 150);
  EXPECT_LT(y[2], 50);
  EXPECT_GT(r[0], 2 * r[1]);        // red
  EXPECT_EQ(errorColour(10.0), r);  // clamped
  EXPECT_EQ(errorColourHex(0).size(), 7u);
  EXPECT_EQ(errorColourHex(0)[0], '#');
  // Red rises towards 90 degrees, green falls beyond it.
  for (double e = 0.1; e <= kPi / 2; e += 0.1) EXPECT_GE(errorColour(e)[0], errorColour(e - 0.1)[0]) << e;
  for (double e = kPi / 2 + 0.1; e <= kPi; e += 0.1) EXPECT_LE(errorColour(e)[1], errorColour(e - 0.1)[1]) << e;
}

struct SvgArrow {
  Eigen::Vector2d tip, base;
  std::string fill;
};

std::vector<SvgArrow> arrowsOf(const std::string& svg) {
  std::vector<SvgArrow> out;
  const std::regex poly(
      R"re(<polygon points="([-\d.]+),([-\d.]+) ([-\d.]+),([-\d.]+) ([-\d.]+),([-\d.]+)" fill="(#[0-9a-f]{6})")re");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), poly); it != std::sregex_iterator(); ++it) {
    const auto& m = *it;
    auto v = [&](int k) { return std::stod(m[k].str()); };
    out.push_back({{v(1), v(2)}, {0.5 * (v(3) + v(5)), 0.5 * (v(4) + v(6))}, m[7].str()});
  }
  return out;
}

TEST(FieldQuiver, SvgHasOneArrowPerDirectionPointingHome) {
  const Dataset ds = gridDataset(5, 4);
  auto rows = makeRows(ds, "g_1_2", "alv", [](GridCell c) -> std::optional<double> {
    if (c.i == 4 && c.j == 0) return std::nullopt;
    if (c.i == 4 && c.j == 3) return kPi;  // one arrow pointing away
    return 0.0;
  });
  const std::string svg = fieldQuiverSvg(rows, ds, "g_1_2", "alv");
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  const auto arrows = arrowsOf(svg);
  ASSERT_EQ(arrows.size(), 18u);  // 20 cells - home - the failed one
  // Home: the ring (r = 7, no fill).
  std::smatch m;
  const std::regex ring(R"re(<circle cx="([-\d.]+)" cy="([-\d.]+)" r="7" fill="none" stroke="#000000")re");
  ASSERT_TRUE(std::regex_search(svg, m, ring));
  const Eigen::Vector2d home(std::stod(m[1].str()), std::stod(m[2].str()));
  int towards = 0, away = 0;
  for (const auto& a : arrows) {
    const Eigen::Vector2d dir = (a.tip - a.base).normalized(), to_home = (home - a.tip).normalized();
    if (dir.dot(to_home) > std::cos(deg2rad(3.0))) {
      ++towards;
      EXPECT_EQ(a.fill, errorColourHex(0));
    } else if (dir.dot(to_home) < -std::cos(deg2rad(3.0))) {
      ++away;
      EXPECT_EQ(a.fill, errorColourHex(kPi));
    }
  }
  EXPECT_EQ(towards, 17);
  EXPECT_EQ(away, 1);
  // The failed cell is a grey dot; the title carries the AAE.
  EXPECT_NE(svg.find(R"(r="2" fill="#999999")"), std::string::npos);
  EXPECT_NE(svg.find("alv, home g_1_2: AAE 10.0 deg"), std::string::npos);  // 180 / 18
  // The catchment area: one shaded cell per start that returns, and its area in the title.
  const auto s = summarizeField(rows, ds, {}).front();
  size_t shaded = 0;
  for (size_t at = svg.find("#e3f4dc"); at != std::string::npos; at = svg.find("#e3f4dc", at + 1)) ++shaded;
  EXPECT_EQ(shaded, static_cast<size_t>(s.catchment_cells));
  EXPECT_GT(s.catchment_cells, 0);
  EXPECT_LT(s.catchment_cells, 19);  // the failed cell and the one pointing away do not return
  EXPECT_NE(svg.find("catchment " + std::to_string(s.catchment_cells) + " m2"), std::string::npos);
  EXPECT_THROW(fieldQuiverSvg(rows, ds, "g_1_2", "rigid"), std::invalid_argument);
}

TEST(FieldQuiver, PngShowsColouredArrowsAndHome) {
  const Dataset ds = gridDataset(4, 3);
  auto rows = makeRows(ds, "g_0_0", "alv", [](GridCell c) -> std::optional<double> {
    return c.j == 2 ? kPi : 0.0;  // the top row points away: red
  });
  const cv::Mat img = fieldQuiverImage(rows, ds, "g_0_0", "alv", 40);
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(img.type(), CV_8UC3);
  const FieldPlotLayout L = fieldPlotLayout(rows, ds, "g_0_0", "alv", 40);
  EXPECT_EQ(img.cols, static_cast<int>(std::ceil(L.width)));
  EXPECT_EQ(img.rows, static_cast<int>(std::ceil(L.height)));
  int green = 0, red = 0;
  for (const FieldArrow& a : L.arrows) {
    const cv::Vec3b p = img.at<cv::Vec3b>(static_cast<int>(std::lround(a.centre.y())),
                                          static_cast<int>(std::lround(a.centre.x())));  // BGR
    if (p[1] > p[2] + 40 && p[1] > p[0] + 40) ++green;
    if (p[2] > p[1] + 80 && p[2] > p[0] + 80) ++red;
  }
  EXPECT_EQ(green, 7);  // rows j = 0, 1 but home
  EXPECT_EQ(red, 4);    // row j = 2
  const Eigen::Vector2d h = L.px(L.home);
  const cv::Vec3b dot = img.at<cv::Vec3b>(static_cast<int>(std::lround(h.y())), static_cast<int>(std::lround(h.x())));
  EXPECT_LT(dot[0] + dot[1] + dot[2], 200);  // the home's black dot
}

}  // namespace
}  // namespace hl
