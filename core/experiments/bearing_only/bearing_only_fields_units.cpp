#include "experiments/bearing_only/bearing_only_fields_units.h"

#include <charconv>
#include <sstream>
#include <stdexcept>

#include "util/csv.h"

namespace hl {

namespace {

// The shortest text that reads back as exactly `v` (std::to_chars: locale-independent).
std::string exact(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

constexpr const char* kStats[] = {"n", "mean", "sd", "median", "p90", "min", "max"};
constexpr const char* kSummaries[] = {"ideal", "pair", "target"};

void writeSummary(std::ostringstream& out, const std::optional<Summary>& s) {
  if (!s) {
    out << ",,,,,,,";
    return;
  }
  out << "," << s->n << "," << exact(s->mean) << "," << exact(s->sd) << "," << exact(s->median) << "," << exact(s->p90)
      << "," << exact(s->min) << "," << exact(s->max);
}

// Reads one row's fields; throws DatasetError or std::invalid_argument naming line and field.
struct RowReader {
  const CsvTable& t;
  const CsvRow& row;
  std::string text(const std::string& col) const { return csvText(row, t.column(col)); }
  double number(const std::string& col) const { return csvNumber(t, row, t.column(col), col); }
  long long integer(const std::string& col, long long min) const {
    const auto v = parseInteger(text(col));
    if (!v || *v < min)
      throw std::invalid_argument("line " + std::to_string(row.line) + ": " + col +
                                  ": expected an integer >= " + std::to_string(min) + ", got '" + text(col) + "'");
    return *v;
  }
  std::optional<Summary> summary(const std::string& prefix) const {
    if (trim(text(prefix + "_n")).empty()) {
      for (const char* stat : kStats)
        if (!trim(text(prefix + "_" + stat)).empty())
          throw std::invalid_argument("line " + std::to_string(row.line) + ": " + prefix + "_" + stat +
                                      ": given without " + prefix + "_n");
      return std::nullopt;
    }
    Summary s;
    s.n = static_cast<size_t>(integer(prefix + "_n", 1));
    s.mean = number(prefix + "_mean");
    s.sd = number(prefix + "_sd");
    s.median = number(prefix + "_median");
    s.p90 = number(prefix + "_p90");
    s.min = number(prefix + "_min");
    s.max = number(prefix + "_max");
    return s;
  }
};

std::string header() {
  std::string h;
  for (const auto& c : bearingOnlyUnitCsvColumns()) h += (h.empty() ? "" : ",") + c;
  return h + "\n";
}

}  // namespace

std::vector<std::string> bearingOnlyUnitCsvColumns() {
  std::vector<std::string> cols = {"method", "sweep", "variable", "value", "trials"};
  for (const char* s : kSummaries)
    for (const char* stat : kStats) cols.push_back(std::string(s) + "_" + stat);
  for (const char* c : {"return_ratio", "failed_share", "seconds", "vectors", "setting_seconds"}) cols.push_back(c);
  return cols;
}

std::string bearingOnlyUnitText(const BearingOnlyFieldsResult& setting) {
  std::ostringstream out;
  for (const auto& row : setting.rows) {
    out << csvEscape(row.method) << "," << csvEscape(row.sweep) << "," << csvEscape(row.variable) << ","
        << exact(row.value) << "," << row.trials;
    writeSummary(out, row.ideal_deg);
    writeSummary(out, row.pair_deg);
    writeSummary(out, row.target_m);
    out << "," << exact(row.return_ratio) << "," << exact(row.failed_share) << "," << exact(row.seconds) << ","
        << row.vectors << "," << exact(setting.seconds) << "\n";
  }
  return out.str();
}

BearingOnlyFieldsResult parseBearingOnlyUnits(const BearingOnlyFieldsOptions& o,
                                              const std::vector<std::string>& texts) {
  const std::vector<BearingOnlySetting> settings = bearingOnlyFieldsSettings(o);
  if (texts.size() != settings.size())
    throw std::invalid_argument("bon-fields: " + std::to_string(texts.size()) + " units given for " +
                                std::to_string(settings.size()) + " settings");
  BearingOnlyFieldsResult result;
  result.options = o;
  for (size_t u = 0; u < texts.size(); ++u) {
    const std::string where = "bon-fields unit " + std::to_string(u);
    try {
      const CsvTable t = parseCsv(header() + texts[u], "rows");  // line 1: the header
      if (t.rows.size() != o.methods.size())
        throw std::invalid_argument(std::to_string(t.rows.size()) + " rows for " + std::to_string(o.methods.size()) +
                                    " methods");
      const BearingOnlySetting& s = settings[u];
      for (size_t m = 0; m < t.rows.size(); ++m) {
        const RowReader r{t, t.rows[m]};
        BearingOnlyRow row;
        row.method = r.text("method");
        row.sweep = r.text("sweep");
        row.variable = r.text("variable");
        row.value = r.number("value");
        if (row.method != o.methods[m] || row.sweep != s.sweep || row.variable != s.variable || row.value != s.value)
          throw std::invalid_argument("line " + std::to_string(t.rows[m].line) + ": row of " + row.method + " at " +
                                      row.sweep + " = " + r.text("value") + ", expected " + o.methods[m] + " at " +
                                      s.sweep + " = " + exact(s.value));
        row.trials = static_cast<int>(r.integer("trials", 0));
        row.ideal_deg = r.summary("ideal");
        row.pair_deg = r.summary("pair");
        row.target_m = r.summary("target");
        row.return_ratio = r.number("return_ratio");
        row.failed_share = r.number("failed_share");
        row.seconds = r.number("seconds");
        row.vectors = r.integer("vectors", 0);
        if (m == 0) result.seconds += r.number("setting_seconds");
        result.rows.push_back(std::move(row));
      }
    } catch (const std::exception& e) {
      throw std::invalid_argument(where + ": " + e.what());
    }
  }
  return result;
}

}  // namespace hl
