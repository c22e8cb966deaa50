#pragma once
// The whole-image homing methods (core/holistic) behind the HomingMethod interface. They use
// the matched view's panoramas (HomingInput::home_panorama, current_panorama), not the
// correspondences, and fail with `degenerate` when the view is no 360-degree panorama.
//
//   hl::HomingVector v = hl::MinWarpingMethod({}).compute(input);   // direction and heading change
//   hl::HomingVector h = hl::RidfMethod({}).compute(input);         // heading change only
//   hl::HomingVector d = hl::DidMethod({}).compute(input);          // needs input.test_views

#include <string>

#include "holistic/image_difference.h"
#include "holistic/min_warping.h"
#include "holistic/panorama.h"
#include "holistic/warping.h"
#include "homing/homing_method.h"

namespace hl {

// Rotational image difference function as a visual compass (Zeil, Hofmann & Chahl 2003).
struct RidfOptions {
  PanoramaPrep prep{.width = 180};
  IdfMetric metric = IdfMetric::Rms;
  std::string check() const;
};

// Matched-filter descent in image distances (Möller & Vardy 2006).
struct MfdidOptions {
  PanoramaPrep prep{.width = 180};
  bool use_compass = true;                 // align by the views' compasses when both have one, else by the RIDF
  IdfMetric ridf_metric = IdfMetric::Rms;  // of the RIDF alignment
  std::string check() const;
};

// Descent in image distances from test views (Zeil, Hofmann & Chahl 2003).
struct DidOptions {
  PanoramaPrep prep{.width = 180};
  IdfMetric metric = IdfMetric::Rms;
  bool use_compass = true;                 // align by the views' compasses when both have one, else by the RIDF
  IdfMetric ridf_metric = IdfMetric::Rms;  // of the RIDF alignment
  double test_step = 0.1;                  // m, playback in a world: the two test steps' length
  std::string check() const;
};

// MinWarping (Möller, Krzykawski & Gerstmayr 2010).
struct MinWarpingOptions {
  PanoramaPrep prep{.width = 96};
  MinWarpingSearch search;
  std::string check() const;
};

// 1D warping (Franz, Schölkopf, Mallot & Bülthoff 1998).
struct WarpingOptions {
  // The horizon ring: the middle fifth of the rows (the floor and ceiling near the robot
  // change most with a step; in room-panorama all rows give 61 degrees AAE, this band 7.7).
  PanoramaPrep prep{.width = 72, .sky_rows = 0.4, .ground_rows = 0.4};
  WarpingSearch search;
  std::string check() const;
};

class RidfMethod : public HomingMethod {
 public:
  explicit RidfMethod(RidfOptions o = {}) : o_(o) {}
  std::string name() const override { return "ridf"; }

 protected:
  HomingVector run(const HomingInput& input) const override;

 private:
  RidfOptions o_;
};

class MfdidMethod : public HomingMethod {
 public:
  explicit MfdidMethod(MfdidOptions o = {}) : o_(o) {}
  std::string name() const override { return "mfdid"; }

 protected:
  HomingVector run(const HomingInput& input) const override;

 private:
  MfdidOptions o_;
};

class DidMethod : public HomingMethod {
 public:
  explicit DidMethod(DidOptions o = {}) : o_(o) {}
  std::string name() const override { return "did"; }

 protected:
  HomingVector run(const HomingInput& input) const override;

 private:
  DidOptions o_;
};

class MinWarpingMethod : public HomingMethod {
 public:
  explicit MinWarpingMethod(MinWarpingOptions o = {}) : o_(o) {}
  std::string name() const override { return "minwarping"; }

 protected:
  HomingVector run(const HomingInput& input) const override;

 private:
  MinWarpingOptions o_;
};

class WarpingMethod : public HomingMethod {
 public:
  explicit WarpingMethod(WarpingOptions o = {}) : o_(o) {}
  std::string name() const override { return "warping"; }

 protected:
  HomingVector run(const HomingInput& input) const override;

 private:
  WarpingOptions o_;
};

}  // namespace hl
