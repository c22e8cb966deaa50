#include "feature_quality.h"

#include <cmath>

#include "geometry/angles.h"
#include "pipeline/correspondences.h"
#include "pipeline/match_quality.h"
#include "sim/render.h"
#include "sim/views.h"
#include "sim/world.h"
#include "util/random.h"

namespace hl::cli {

namespace {

struct Placement {
  Pose home, current;
};

// Home anywhere in the world's open area (keeping `d` clear of its border), current `d`
// away in a random direction with a bounded turn.
Placement place(const World& w, double d, double roll, double max_turn, Rng& rng) {
  const auto lo = w.open_area.min(), hi = w.open_area.max();
  const double mx = std::min(d, 0.45 * (hi.x() - lo.x())), my = std::min(d, 0.45 * (hi.y() - lo.y()));
  Placement p;
  p.home.x = rng.uniform(lo.x() + mx, hi.x() - mx);
  p.home.y = rng.uniform(lo.y() + my, hi.y() - my);
  p.home.heading = rng.uniform(-kPi, kPi);
  const double a = rng.uniform(-kPi, kPi);
  p.current.x = p.home.x + d * std::cos(a);
  p.current.y = p.home.y + d * std::sin(a);
  p.current.heading = wrap(p.home.heading + rng.uniform(-max_turn, max_turn));
  p.current.tilt.roll = roll;
  return p;
}

// The pair as it was before epipolar verification: its outliers count as kept again.
PairMatches withGeometricOutliers(const PairMatches& m) {
  PairMatches u = m;
  u.correspondences.clear();
  for (const Match& x : m.result.matches) {
    if (!x.kept() && x.status != MatchStatus::GeometricOutlier) continue;
    const auto& kh = m.home.keypoints[static_cast<size_t>(x.home)];
    const auto& kc = m.current.keypoints[static_cast<size_t>(x.current)];
    u.correspondences.push_back({observe(m.home_view, kh.pt), observe(m.current_view, kc.pt), -1});
  }
  return u;
}

}  // namespace

std::vector<QualityRow> featureQuality(const QualitySweep& s, const JobContext& ctx) {
  const World world = makeWorld(s.world);
  const ViewSpec spec = s.view == "pano" ? simPanoramaSpec() : simStripSpec(s.sub_width, s.sub_height);
  // Render every pair once; all extractors see the same images.
  struct RenderedPair {
    double distance, roll_deg;
    Placement placement;
    View home, current;
  };
  std::vector<RenderedPair> pairs;
  Rng rng(s.seed);
  for (double d : s.distances)
    for (double r : s.rolls_deg)
      for (int i = 0; i < s.pairs; ++i)
        pairs.push_back({d, r, place(world, d, deg2rad(r), deg2rad(s.max_turn_deg), rng), {}, {}});
  for (size_t i = 0; i < pairs.size(); ++i) {
    ctx.throwIfCancelled();
    pairs[i].home = render(world, spec, pairs[i].placement.home);
    pairs[i].current = render(world, spec, pairs[i].placement.current);
    ctx.report(0.5 * static_cast<double>(i + 1) / static_cast<double>(pairs.size()), "rendering");
  }
  std::vector<QualityRow> rows;
  size_t done = 0;
  for (const auto& name : s.extractors) {
    FeatureOptions o = s.features;
    o.extractor.name = name;
    for (double d : s.distances)
      for (double r : s.rolls_deg) {
        QualityRow row{name, d, r, 0, 0, 0, 0, 0};
        int correct = 0, graded = 0, unverified_correct = 0, unverified_graded = 0;
        for (const auto& p : pairs) {
          if (p.distance != d || p.roll_deg != r) continue;
          ctx.throwIfCancelled();
          const PairMatches m = matchViews(p.home, p.current, o, nullptr);
          const MatchGrades g = gradeMatches(m, p.placement.home, p.placement.current);
          ++row.pairs;
          row.kept += m.result.kept();
          row.features += 0.5 * static_cast<double>(m.home.size() + m.current.size());
          correct += g.correct;
          graded += g.correct + g.wrong;
          const MatchGrades u = gradeMatches(withGeometricOutliers(m), p.placement.home, p.placement.current);
          unverified_correct += u.correct;
          unverified_graded += u.correct + u.wrong;
          ctx.report(0.5 + 0.5 * static_cast<double>(++done) / static_cast<double>(pairs.size() * s.extractors.size()),
                     "matching");
        }
        if (row.pairs > 0) {
          row.kept /= row.pairs;
          row.features /= row.pairs;
        }
        row.correct_share = graded > 0 ? static_cast<double>(correct) / graded : 0.0;
        row.unverified_share =
            unverified_graded > 0 ? static_cast<double>(unverified_correct) / unverified_graded : 0.0;
        rows.push_back(row);
      }
  }
  return rows;
}

}  // namespace hl::cli
