#include "homing/holistic_methods.h"

#include <cmath>
#include <optional>
#include <stdexcept>

#include "geometry/angles.h"
#include "holistic/did.h"
#include "holistic/mfdid.h"

namespace hl {

namespace {

struct Prepared {
  HolisticImage home, current;
};

// Both panoramas prepared alike, or the failure that says why there are none.
std::optional<Prepared> prepare(const HomingInput& in, const PanoramaPrep& prep, HomingVector* failed) {
  const size_t n = in.matches.size();
  if (!in.home_panorama || !in.current_panorama) {
    *failed =
        failure(HomingStatus::Degenerate, "needs the two views' panoramas (the view is no 360-degree panorama)", n);
    return std::nullopt;
  }
  try {
    Prepared p{preparePanorama(*in.home_panorama, prep), preparePanorama(*in.current_panorama, prep)};
    if (p.home.pixels.size() != p.current.pixels.size() ||
        std::abs(wrap(p.home.bearing0 - p.current.bearing0)) > 1e-9) {
      *failed = failure(HomingStatus::Degenerate, "the home and current panoramas differ in size or orientation", n);
      return std::nullopt;
    }
    return p;
  } catch (const std::invalid_argument& e) {
    *failed = failure(HomingStatus::Degenerate, e.what(), n);
    return std::nullopt;
  }
}

// MFDID's and DID's turn into the home's orientation, wrap(theta_home - theta_current): by the
// compasses when both views have one (and use_compass), else by the RIDF, which `v`'s reason says.
double alignmentTurn(const HomingInput& in, const Prepared& p, bool use_compass, IdfMetric ridf_metric,
                     HomingVector* v) {
  if (use_compass && in.home_compass && in.current_compass) return wrap(*in.home_compass - *in.current_compass);
  v->reason = "aligned by the RIDF (no compass in both views)";
  return ridfMinimum(rotationalIdf(p.home, p.current, ridf_metric), p.home.step()).heading_change;
}

}  // namespace

std::string RidfOptions::check() const { return prep.check(); }

std::string MfdidOptions::check() const { return prep.check(); }

std::string DidOptions::check() const {
  if (std::string e = prep.check(); !e.empty()) return e;
  if (!(std::isfinite(test_step) && test_step > 0)) return "did.test_step_m must be positive";
  return {};
}

std::string WarpingOptions::check() const {
  if (std::string e = prep.check(); !e.empty()) return e;
  return search.check();
}

std::string MinWarpingOptions::check() const {
  if (std::string e = prep.check(); !e.empty()) return e;
  return search.check(prep.width);
}

HomingVector RidfMethod::run(const HomingInput& in) const {
  HomingVector v;
  const auto p = prepare(in, o_.prep, &v);
  if (!p) return v;
  const RidfMinimum m = ridfMinimum(rotationalIdf(p->home, p->current, o_.metric), p->home.step());
  if (!(m.depth > 0))
    return failure(HomingStatus::Degenerate, "the image difference does not change with rotation (flat images?)",
                   in.matches.size());
  v.heading_change = m.heading_change;
  v.has_direction = false;
  v.reason = "rotational catchment " + std::to_string(static_cast<int>(std::lround(rad2deg(m.catchment)))) + " deg";
  return v;
}

HomingVector MfdidMethod::run(const HomingInput& in) const {
  HomingVector v;
  const auto p = prepare(in, o_.prep, &v);
  if (!p) return v;
  const double turn = alignmentTurn(in, *p, o_.use_compass, o_.ridf_metric, &v);
  double applied = 0.0;  // the turn rounded to whole columns, as the image was turned
  const MfdidGradient g = mfdidGradient(p->home, alignToHome(p->current, turn, &applied));
  if (!(std::hypot(g.gx, g.gy) > 1e-12))
    return failure(HomingStatus::Degenerate, "the image distance has no gradient (at home?)", in.matches.size());
  v.direction = wrap(g.direction() + applied);  // home frame -> current frame
  v.heading_change = turn;
  return v;
}

HomingVector DidMethod::run(const HomingInput& in) const {
  HomingVector v;
  const auto p = prepare(in, o_.prep, &v);
  if (!p) return v;
  const size_t n = in.matches.size();
  if (in.test_views.size() < 2)
    return failure(HomingStatus::Degenerate,
                   "needs views a short step away: grid neighbours (field, home) or test steps (playback in a world)",
                   n);
  const double turn = alignmentTurn(in, *p, o_.use_compass, o_.ridf_metric, &v);
  const double d0 = imageDifference(p->home.pixels, alignToHome(p->current, turn).pixels, o_.metric);
  std::vector<DidSample> samples;
  try {
    for (const TestView& t : in.test_views) {
      const HolisticImage h = preparePanorama(t.view, o_.prep);
      if (h.pixels.size() != p->home.pixels.size())
        return failure(HomingStatus::Degenerate, "a test view differs in size", n);
      // A test view facing theta_current + turn_k needs theta_home - that to reach the home's orientation.
      samples.push_back(
          {t.offset, imageDifference(p->home.pixels, alignToHome(h, wrap(turn - t.turn)).pixels, o_.metric)});
    }
  } catch (const std::invalid_argument& e) {
    return failure(HomingStatus::Degenerate, std::string("test view: ") + e.what(), n);
  }
  const std::optional<Eigen::Vector2d> g = didGradient(d0, samples);
  if (!g) return failure(HomingStatus::Degenerate, "the test views lie on one line: no gradient across it", n);
  if (!(g->norm() > 1e-12))
    return failure(HomingStatus::Degenerate, "the image distance has no gradient (at home?)", n);
  v.direction = std::atan2(-g->y(), -g->x());  // the offsets are in the current frame
  v.heading_change = turn;
  return v;
}

HomingVector MinWarpingMethod::run(const HomingInput& in) const {
  HomingVector v;
  const auto p = prepare(in, o_.prep, &v);
  if (!p) return v;
  if (const std::string e = o_.search.check(p->home.columns()); !e.empty())
    return failure(HomingStatus::Degenerate, e, in.matches.size());
  const MinWarpingResult r = minWarping(p->home, p->current, o_.search);
  if (!(r.score < r.mean_score))
    return failure(HomingStatus::Degenerate, "every direction and turn fits alike (flat images?)", in.matches.size());
  v.direction = r.home_direction;
  v.heading_change = r.heading_change;
  return v;
}

HomingVector WarpingMethod::run(const HomingInput& in) const {
  HomingVector v;
  const auto p = prepare(in, o_.prep, &v);
  if (!p) return v;
  const WarpingResult r = warping(p->home, p->current, o_.search);
  if (!(r.mean_score > 1e-12 && r.score < r.mean_score))  // grey levels in [0, 1]: 1e-12 is rounding noise
    return failure(HomingStatus::Degenerate, "every prediction fits alike (flat images?)", in.matches.size());
  v.direction = r.home_direction;
  v.heading_change = r.heading_change;
  return v;
}

}  // namespace hl
