#include "eval/result_json.h"

#include <stdexcept>

#include "geometry/angles.h"

namespace hl {

nlohmann::ordered_json summaryJson(const std::optional<Summary>& s) {
  using Json = nlohmann::ordered_json;
  if (!s) return nullptr;
  return Json{{"n", s->n},     {"mean", s->mean}, {"sd", s->sd},  {"median", s->median},
              {"p90", s->p90}, {"min", s->min},   {"max", s->max}};
}

nlohmann::ordered_json poseJson(const Pose& p) {
  return {{"x_m", p.x},
          {"y_m", p.y},
          {"heading_deg", rad2deg(p.heading)},
          {"roll_deg", rad2deg(p.tilt.roll)},
          {"pitch_deg", rad2deg(p.tilt.pitch)}};
}

nlohmann::ordered_json optionalJson(const std::optional<double>& v) {
  return v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json(nullptr);
}

void embedOptions(nlohmann::ordered_json& j, const std::string& options, const std::string& writer) {
  if (options.empty()) return;
  nlohmann::ordered_json o = nlohmann::ordered_json::parse(options, nullptr, /*allow_exceptions=*/false);
  if (o.is_discarded() || !o.is_object()) throw std::invalid_argument(writer + ": options is not a JSON object text");
  j["options"] = std::move(o);
}

}  // namespace hl
