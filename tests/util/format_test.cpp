// Number text and the SVG writer.
#include <gtest/gtest.h>

#include <clocale>

#include "util/number_format.h"
#include "util/svg.h"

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

}  // namespace
}  // namespace hl
