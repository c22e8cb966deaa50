#pragma once
// DID, descent in image distances (Zeil, Hofmann & Chahl 2003): the gradient of the image
// difference to home, measured from views taken a short known step from the current place
// (grid neighbours, or test steps in a world), all turned into the home's orientation
// (docs/algorithms.md 7.7). Home lies down the gradient.
//
//   std::vector<hl::DidSample> s = {{{0.1, 0}, d_x}, {{0, 0.1}, d_y}};   // offsets, their IDFs
//   std::optional<Eigen::Vector2d> g = hl::didGradient(d_here, s);        // dIDF/dx, dIDF/dy

#include <optional>
#include <vector>

#include <Eigen/Core>

namespace hl {

struct DidSample {
  Eigen::Vector2d offset{0, 0};  // m, where the view was taken, in the frame the gradient is wanted in
  double difference = 0.0;       // its image difference to home
};

// The least-squares gradient g of d(p) ~ d0 + g . p over the samples; std::nullopt when
// they do not span the plane (fewer than two, or all on one line through the current place).
std::optional<Eigen::Vector2d> didGradient(double d0, const std::vector<DidSample>& samples);

}  // namespace hl
