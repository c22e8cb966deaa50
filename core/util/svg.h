#pragma once
// A small dependency-free SVG 1.1 writer for the experiments' figures: lines, polylines,
// rectangles, circles, text and translated groups. Coordinates are pixels, y down; numbers
// are written locale-independently with two decimals, so the same drawing gives the same bytes.
//
//   hl::SvgWriter svg(400, 300);
//   svg.rect(0, 0, 400, 300, hl::fillStyle("#ffffff"));
//   svg.line(10, 290, 390, 10, hl::strokeStyle("#1f77b4", /*width=*/2));
//   svg.text(200, 20, "title", hl::textStyle(14, hl::SvgAnchor::Middle));
//   std::string text = svg.str();

#include <string>
#include <vector>

#include <Eigen/Core>

namespace hl {

struct SvgStyle {
  std::string stroke = "none";  // colour, e.g. "#1f77b4"; "none" draws no outline
  std::string fill = "none";    // colour; "none" leaves the inside empty
  double stroke_width = 1.0;    // px
  std::string dash;             // stroke-dasharray, e.g. "4 2"; empty = solid
  double opacity = 1.0;         // 0..1
};

enum class SvgAnchor { Start, Middle, End };

struct SvgTextStyle {
  double size = 12.0;                   // px
  SvgAnchor anchor = SvgAnchor::Start;  // horizontal alignment at x
  double rotate = 0.0;                  // degrees, clockwise about (x, y)
  std::string fill = "#000000";         // colour
  bool bold = false;                    // font-weight bold
};

// Shorthands: an outline without fill, a fill without outline, and text.
SvgStyle strokeStyle(const std::string& colour, double width = 1.0, double opacity = 1.0);
SvgStyle fillStyle(const std::string& colour);
SvgTextStyle textStyle(double size, SvgAnchor anchor = SvgAnchor::Start, bool bold = false, double rotate = 0.0);

class SvgWriter {
 public:
  SvgWriter(double width, double height);  // throws std::invalid_argument unless both > 0

  void line(double x1, double y1, double x2, double y2, const SvgStyle& s);
  void polyline(const std::vector<Eigen::Vector2d>& points, const SvgStyle& s);
  void polygon(const std::vector<Eigen::Vector2d>& points, const SvgStyle& s);
  void rect(double x, double y, double w, double h, const SvgStyle& s);
  void circle(double cx, double cy, double r, const SvgStyle& s);
  void text(double x, double y, const std::string& text, const SvgTextStyle& s = {});
  // Everything drawn until endGroup() is shifted by (dx, dy).
  void beginGroup(double dx, double dy);
  void endGroup();

  // The document. Throws std::logic_error while a group is open.
  std::string str() const;

 private:
  std::string style(const SvgStyle& s) const;
  double width_, height_;
  int open_groups_ = 0;
  std::string body_;
};

// Text with &, <, >, " and ' escaped for XML.
std::string svgEscape(const std::string& text);

}  // namespace hl
