#pragma once
// The options of every method in one value: what presets, the command line and the GUI
// options form bind to (COLMAP style). Defaults are the papers' values.
//
//   hl::HomingOptions o;                       // all defaults
//   o.rhsv.tilt_model = hl::TiltModel::PaperEq6;
//   if (std::string e = o.check(); !e.empty()) error(e);

#include <string>

#include "homing/alv.h"
#include "homing/argyros.h"
#include "homing/goedeme_ransac.h"
#include "homing/goedeme_tracker.h"
#include "homing/gradient.h"
#include "homing/holistic_methods.h"
#include "homing/hsv.h"
#include "homing/predsearch.h"
#include "homing/rhsv.h"
#include "homing/rigid.h"

namespace hl {

struct HomingOptions {
  HsvOptions hsv;                       // "hsv"
  RhsvOptions rhsv;                     // "rhsv"
  ArgyrosOptions argyros;               // "argyros"
  GoedemeRansacOptions goedeme_ransac;  // "goedeme-ransac"
  GoedemeEkfOptions goedeme_ekf;        // "goedeme-ekf"
  AlvOptions alv;                       // "alv"
  PredSearchOptions predsearch;         // "predsearch"
  GradientOptions gradient;             // "grad-aw", "grad-nw", "grad-kw" (weighting set by the name)
  RigidOptions rigid;                   // "rigid"
  RidfOptions ridf;                     // "ridf"
  DidOptions did;                       // "did"
  MfdidOptions mfdid;                   // "mfdid"
  WarpingOptions warping;               // "warping"
  MinWarpingOptions minwarping;         // "minwarping"
  // Every section's check(), each message prefixed with its method name; empty if valid.
  std::string check() const;
};

}  // namespace hl
