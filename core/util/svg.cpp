#include "util/svg.h"

#include <cmath>
#include <stdexcept>

#include "util/number_format.h"

namespace hl {

namespace {

std::string svgNum(double v) {
  if (!std::isfinite(v)) throw std::invalid_argument("SvgWriter: coordinates must be finite");
  return formatShort(v, 2);
}

std::string points(const std::vector<Eigen::Vector2d>& pts) {
  std::string s;
  for (const auto& p : pts) s += (s.empty() ? "" : " ") + svgNum(p.x()) + "," + svgNum(p.y());
  return s;
}

}  // namespace

SvgStyle strokeStyle(const std::string& colour, double width, double opacity) {
  SvgStyle s;
  s.stroke = colour;
  s.stroke_width = width;
  s.opacity = opacity;
  return s;
}

SvgStyle fillStyle(const std::string& colour) {
  SvgStyle s;
  s.fill = colour;
  return s;
}

SvgTextStyle textStyle(double size, SvgAnchor anchor, bool bold, double rotate) {
  SvgTextStyle t;
  t.size = size;
  t.anchor = anchor;
  t.bold = bold;
  t.rotate = rotate;
  return t;
}

std::string svgEscape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

SvgWriter::SvgWriter(double width, double height) : width_(width), height_(height) {
  if (!(width > 0) || !(height > 0) || !std::isfinite(width) || !std::isfinite(height))
    throw std::invalid_argument("SvgWriter: width and height must be positive");
}

std::string SvgWriter::style(const SvgStyle& s) const {
  std::string a = " fill=\"" + svgEscape(s.fill) + "\" stroke=\"" + svgEscape(s.stroke) + "\"";
  if (s.stroke != "none") a += " stroke-width=\"" + svgNum(s.stroke_width) + "\"";
  if (!s.dash.empty()) a += " stroke-dasharray=\"" + svgEscape(s.dash) + "\"";
  if (s.opacity < 1.0) a += " opacity=\"" + svgNum(std::max(0.0, s.opacity)) + "\"";
  return a;
}

void SvgWriter::line(double x1, double y1, double x2, double y2, const SvgStyle& s) {
  body_ += "<line x1=\"" + svgNum(x1) + "\" y1=\"" + svgNum(y1) + "\" x2=\"" + svgNum(x2) + "\" y2=\"" + svgNum(y2) +
           "\"" + style(s) + "/>\n";
}

void SvgWriter::polyline(const std::vector<Eigen::Vector2d>& pts, const SvgStyle& s) {
  if (pts.empty()) return;
  body_ += "<polyline points=\"" + points(pts) + "\"" + style(s) + "/>\n";
}

void SvgWriter::polygon(const std::vector<Eigen::Vector2d>& pts, const SvgStyle& s) {
  if (pts.empty()) return;
  body_ += "<polygon points=\"" + points(pts) + "\"" + style(s) + "/>\n";
}

void SvgWriter::rect(double x, double y, double w, double h, const SvgStyle& s) {
  body_ += "<rect x=\"" + svgNum(x) + "\" y=\"" + svgNum(y) + "\" width=\"" + svgNum(std::max(0.0, w)) +
           "\" height=\"" + svgNum(std::max(0.0, h)) + "\"" + style(s) + "/>\n";
}

void SvgWriter::circle(double cx, double cy, double r, const SvgStyle& s) {
  body_ += "<circle cx=\"" + svgNum(cx) + "\" cy=\"" + svgNum(cy) + "\" r=\"" + svgNum(std::max(0.0, r)) + "\"" +
           style(s) + "/>\n";
}

void SvgWriter::text(double x, double y, const std::string& text, const SvgTextStyle& s) {
  const char* anchor = s.anchor == SvgAnchor::Middle ? "middle" : (s.anchor == SvgAnchor::End ? "end" : "start");
  body_ += "<text x=\"" + svgNum(x) + "\" y=\"" + svgNum(y) + "\" font-size=\"" + svgNum(s.size) + "\" text-anchor=\"" +
           anchor + "\" fill=\"" + svgEscape(s.fill) + "\"";
  if (s.bold) body_ += " font-weight=\"bold\"";
  if (s.rotate != 0.0) body_ += " transform=\"rotate(" + svgNum(s.rotate) + " " + svgNum(x) + " " + svgNum(y) + ")\"";
  body_ += ">" + svgEscape(text) + "</text>\n";
}

void SvgWriter::beginGroup(double dx, double dy) {
  body_ += "<g transform=\"translate(" + svgNum(dx) + " " + svgNum(dy) + ")\">\n";
  ++open_groups_;
}

void SvgWriter::endGroup() {
  if (open_groups_ == 0) throw std::logic_error("SvgWriter: endGroup() without beginGroup()");
  body_ += "</g>\n";
  --open_groups_;
}

std::string SvgWriter::str() const {
  if (open_groups_ != 0) throw std::logic_error("SvgWriter: a group is still open");
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" "
         "width=\"" +
         svgNum(width_) + "\" height=\"" + svgNum(height_) + "\" viewBox=\"0 0 " + svgNum(width_) + " " +
         svgNum(height_) + "\" font-family=\"sans-serif\">\n" + body_ + "</svg>\n";
}

}  // namespace hl
