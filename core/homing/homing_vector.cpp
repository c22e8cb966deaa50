#include "homing/homing_vector.h"

namespace hl {

std::string toString(HomingStatus s) {
  switch (s) {
    case HomingStatus::Ok: return "ok";
    case HomingStatus::TooFewMatches: return "too-few-matches";
    case HomingStatus::Degenerate: return "degenerate";
  }
  return "unknown";
}

std::string toString(MatchFlags f) {
  std::string s;
  auto add = [&](MatchFlag bit, const char* name) {
    if (!f.has(bit)) return;
    if (!s.empty()) s += '|';
    s += name;
  };
  add(MatchFlag::Used, "used");
  add(MatchFlag::Outlier, "outlier");
  add(MatchFlag::FilteredNear, "filtered-near");
  add(MatchFlag::NoDepth, "no-depth");
  return s;
}

HomingVector failure(HomingStatus status, std::string reason, size_t n) {
  HomingVector v;
  v.status = status;
  v.reason = std::move(reason);
  v.flags.assign(n, MatchFlags{});
  return v;
}

int countUsed(const std::vector<MatchFlags>& flags) {
  int n = 0;
  for (const auto& f : flags) n += f.has(MatchFlag::Used) ? 1 : 0;
  return n;
}

}  // namespace hl
