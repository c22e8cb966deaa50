#include "eval/result_json.h"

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

}  // namespace hl
