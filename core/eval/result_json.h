#pragma once
// JSON pieces every result writer shares, so each is written one way: a Summary's
// statistics, a pose (metres and degrees), an optional number, a run's embedded options.
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "geometry/pose.h"
#include "util/statistics.h"

namespace hl {

// {"n", "mean", "sd", "median", "p90", "min", "max"}, null without a summary.
nlohmann::ordered_json summaryJson(const std::optional<Summary>& s);
// {"x_m", "y_m", "heading_deg", "roll_deg", "pitch_deg"}.
nlohmann::ordered_json poseJson(const Pose& p);
// The value, or null.
nlohmann::ordered_json optionalJson(const std::optional<double>& v);
// j["options"] = the object `options` holds (a JSON object text), nothing for ""; anything else
// throws std::invalid_argument naming `writer`.
void embedOptions(nlohmann::ordered_json& j, const std::string& options, const std::string& writer);

}  // namespace hl
