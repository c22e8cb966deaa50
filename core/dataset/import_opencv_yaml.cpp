#include "dataset/import_opencv_yaml.h"

#include "util/errors.h"

namespace hl {

namespace {

void blank(std::string& s, const std::string& what) {
  for (size_t at = s.find(what); at != std::string::npos; at = s.find(what, at + what.size()))
    s.replace(at, what.size(), std::string(what.size(), ' '));
}

}  // namespace

YAML::Node parseOpenCvYaml(const std::string& text, const YamlCtx& y) {
  if (text.find('\0') != std::string::npos) throw DatasetError(y.file, 0, "", "NUL byte in a text file");
  std::string t = text;
  // Directives ("%YAML:1.0", "%YAML 1.0", "%TAG ...") sit at the start of lines before "---".
  for (size_t pos = 0; pos < t.size();) {
    const size_t eol = std::min(t.find('\n', pos), t.size());
    if (t[pos] == '%') t.replace(pos, eol - pos, std::string(eol - pos, ' '));
    pos = eol + 1;
  }
  blank(t, "!!opencv-nd-matrix");
  blank(t, "!!opencv-matrix");
  blank(t, "!!opencv-sparse-matrix");
  return y.parse(t);
}

std::vector<double> openCvMatrix(const YamlCtx& y, const YAML::Node& n, const std::string& field, int rows, int cols) {
  const size_t count = static_cast<size_t>(rows) * static_cast<size_t>(cols);
  if (!n.IsDefined()) y.fail(n, field, "required field is missing");
  if (n.IsSequence()) return y.numbers(n, field, count, count);
  if (!n.IsMap()) y.fail(n, field, "expected a matrix {rows, cols, dt, data} or a list of numbers");
  const int r = y.integer(y.required(n, "rows", field + ".rows"), field + ".rows", 1, 64);
  const int c = y.integer(y.required(n, "cols", field + ".cols"), field + ".cols", 1, 64);
  if (r != rows || c != cols)
    y.fail(n, field,
           "expected a " + std::to_string(rows) + " x " + std::to_string(cols) + " matrix, got " + std::to_string(r) +
               " x " + std::to_string(c));
  return y.numbers(y.required(n, "data", field + ".data"), field + ".data", count, count);
}

bool openCvBool(const YamlCtx& y, const YAML::Node& n, const std::string& field) {
  if (!n.IsDefined()) y.fail(n, field, "required field is missing");
  const std::string s = y.text(n, field);
  if (s == "1" || s == "true") return true;
  if (s == "0" || s == "false") return false;
  y.fail(n, field, "expected 0 or 1, got '" + s + "'");
}

}  // namespace hl
