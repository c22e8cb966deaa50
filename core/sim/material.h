#pragma once
// How a surface looks: a deterministic procedural texture (from a seed) or a solid colour.
// Procedural textures are evaluated in surface coordinates in metres, so a surface point
// has the same colour in every view.
//
//   hl::Material wall = hl::Material::procedural(hl::hashCombine(world_seed, 7));
//   hl::Material marker = hl::Material::solid({255, 255, 255});   // BGR

#include <array>
#include <cstdint>

#include <opencv2/core/matx.hpp>

namespace hl {

struct Material {
  enum class Kind { Procedural, Solid };
  Kind kind = Kind::Solid;
  cv::Vec3f colour{128, 128, 128};     // BGR 0..255; Solid: the colour, Procedural: the mean tone
  uint64_t seed = 0;                   // Procedural: pattern and palette
  double scale = 1.0;                  // Procedural: size of the pattern (1 = features from ~1 cm to ~1 m)
  std::array<cv::Vec3f, 4> palette{};  // Procedural: derived from the seed by procedural()
  bool shaded = true;                  // false: no normal-dependent shading (markers in tests)

  static Material procedural(uint64_t seed, double scale = 1.0);
  static Material solid(cv::Vec3f bgr, bool shaded = true);
};

}  // namespace hl
