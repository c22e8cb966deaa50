#include "eval/implied_target.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "util/statistics.h"

namespace hl {

std::string ImpliedTargetOptions::check() const {
  std::ostringstream e;
  if (start_stride < 1) e << "start_stride must be >= 1; ";
  if (!(step > 0) || !std::isfinite(step)) e << "step must be positive; ";
  if (!(min_step > 0) || !(min_step <= step)) e << "min_step must be positive and at most step; ";
  if (max_steps < 1) e << "max_steps must be >= 1; ";
  if (!(return_radius > 0) || !std::isfinite(return_radius)) e << "return_radius must be positive; ";
  std::string s = e.str();
  if (!s.empty()) s.resize(s.size() - 2);
  return s;
}

Eigen::Vector2d followField(const VectorField& f, const Eigen::Vector2d& start, const ImpliedTargetOptions& o) {
  return followField(FieldSampler(f), start, o);
}

Eigen::Vector2d followField(const FieldSampler& sampleField, const Eigen::Vector2d& start,
                            const ImpliedTargetOptions& o) {
  Eigen::Vector2d p = start, last(0, 0);
  double step = o.step;
  for (int k = 0; k < o.max_steps; ++k) {
    const auto v = sampleField(p);
    if (!v || v->norm() < 1e-9) break;  // left the grid, or a sink
    const Eigen::Vector2d u = v->normalized();
    if (k > 0 && u.dot(last) < 0) {
      step *= 0.5;  // the field turned back: we passed its sink
      if (step < o.min_step) break;
    }
    const Eigen::Vector2d next = p + step * u;
    if (!sampleField(next)) break;  // stay on the grid: the end point is the last position inside
    p = next;
    last = u;
  }
  return p;
}

std::optional<ImpliedTarget> impliedTarget(const VectorField& f, const Eigen::Vector2d& home,
                                           const ImpliedTargetOptions& o) {
  if (const std::string e = o.check(); !e.empty()) throw std::invalid_argument("ImpliedTargetOptions: " + e);
  ImpliedTarget t;
  std::vector<double> xs, ys;
  int returned = 0;
  const FieldSampler sampler(f);
  for (int j = 0; j < f.grid.ny; j += o.start_stride)
    for (int i = 0; i < f.grid.nx; i += o.start_stride) {
      if (!f.at(i, j)) continue;
      const Eigen::Vector2d end = followField(sampler, f.grid.position({i, j}), o);
      t.ends.push_back(end);
      xs.push_back(end.x());
      ys.push_back(end.y());
      if ((end - home).norm() <= o.return_radius) ++returned;
    }
  if (t.ends.empty()) return std::nullopt;
  t.target = {median(xs), median(ys)};
  t.distance = (t.target - home).norm();
  t.return_ratio = static_cast<double>(returned) / static_cast<double>(t.ends.size());
  return t;
}

}  // namespace hl
