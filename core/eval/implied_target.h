#pragma once
// The target implied by one homing vector field (Schroeter & Newman 2008 Fig. 5; docs/evaluation.md): follow the
// field (bilinearly interpolated, so sub-cell targets are found) from start cells spread over
// the grid until the walk settles, and take where the walks end.
//
//   hl::ImpliedTargetOptions o;                          // 11 x 11 starts on a 51 x 51 grid
//   std::optional<hl::ImpliedTarget> t = hl::impliedTarget(field, {0, 0}, o);
//   print(t->distance, t->return_ratio);                  // m from home; share of starts that got home
//
// A walk takes steps of `step` along the field; when the field turns back (the new direction
// more than 90 degrees from the last) the step halves, and the walk ends when the step falls
// below `min_step`, the field vanishes (a sink, e.g. home), the walk leaves the grid, or after
// `max_steps`. The target is the component-wise median of the end points: one number per field
// that a few starts caught in a spurious sink do not move.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "eval/vector_field.h"

namespace hl {

struct ImpliedTargetOptions {
  int start_stride = 5;        // cells between start cells along each axis (51 x 51 grid: 11 x 11 starts)
  double step = 0.05;          // m, first step length (a quarter of Schroeter & Newman's 0.2 m cells)
  double min_step = 0.002;     // m, the walk ends once halving makes the step shorter
  int max_steps = 500;         // step budget per walk
  double return_radius = 0.5;  // m, a walk "returns" when it ends this close to home
  std::string check() const;   // empty if valid, else what is wrong
};

struct ImpliedTarget {
  std::vector<Eigen::Vector2d> ends;  // end point of every walk
  Eigen::Vector2d target{0, 0};       // component-wise median of the end points
  double distance = 0.0;              // m, |target - home|
  double return_ratio = 0.0;          // share of walks ending within return_radius of home
};

// The end point of one walk from `start`.
Eigen::Vector2d followField(const VectorField& f, const Eigen::Vector2d& start, const ImpliedTargetOptions& o);
Eigen::Vector2d followField(const FieldSampler& f, const Eigen::Vector2d& start, const ImpliedTargetOptions& o);

// Walks from every start_stride-th cell in both directions (cells without a direction are
// skipped). std::nullopt when no start cell has a direction; throws std::invalid_argument for
// invalid options.
std::optional<ImpliedTarget> impliedTarget(const VectorField& f, const Eigen::Vector2d& home,
                                           const ImpliedTargetOptions& o);

}  // namespace hl
