// The option tables of rhsv-tilt and rhsv-clutter, and their defaults.
#include "experiments/playback/rhsv_experiments.h"
#include "experiments/playback/trial_option_rows.h"

namespace hl {

namespace {
const char* kStripHelp = "WxH of each of the 5 stereo strip sub-images (Fang & Lyons 2018: 320x240)";
}  // namespace

RhsvTiltOptions rhsvTiltDefaults() {
  RhsvTiltOptions o;
  o.base.trials = 30;  // the paper's 10 have little power against an effect of this size; its 10 are reported too
  o.base.max_steps = 30;
  o.base.extractor = "sift";  // Fang & Lyons match SIFT features (upright SIFT is the omnidirectional papers')
  return o;
}

RhsvClutterOptions rhsvClutterDefaults() {
  RhsvClutterOptions o;
  o.base.max_steps = 60;  // the way round the barriers is long
  o.base.extractor = "sift";
  return o;
}

const OptionTable<RhsvTiltOptions>& rhsvTiltOptionTable() {
  static const OptionTable<RhsvTiltOptions> table = [] {
    OptionTable<RhsvTiltOptions> t;
    OptionTableBuilder<RhsvTiltOptions> b(t, "rhsv-tilt");
    addTrialOptionRows(b, HL_OPTION(o.base), kStripHelp);
    b.degrees("roll", HL_OPTION(o.roll),
              {.help = "roll of the robot when the home view is taken", .source = "Fang & Lyons 2018 section 4.1"},
              -60.0, 60.0);
    b.metres("min-start-distance", HL_OPTION(o.min_start_distance), {.help = "start at least this far from home"}, 0.0,
             3.0);
    b.degrees("heading-spread", HL_OPTION(o.heading_spread),
              {.help = "start heading = home heading + U(-spread, spread)"}, 0.0, 180.0);
    b.metres("max-lateral", HL_OPTION(o.max_lateral),
             {.help = "near-axis starts: the offset across the home's heading at most this (HSV stalls from "
                      "lateral offsets)"},
             0.0, 10.0);
    b.choice("starts", HL_OPTION(o.starts), {"axis", "any", "both"},
             {.help = "axis (within --max-lateral of home's axis), any (the paper's arbitrary starts) or both"});
    return t;
  }();
  return table;
}

const OptionTable<RhsvClutterOptions>& rhsvClutterOptionTable() {
  static const OptionTable<RhsvClutterOptions> table = [] {
    OptionTable<RhsvClutterOptions> t;
    OptionTableBuilder<RhsvClutterOptions> b(t, "rhsv-clutter");
    addTrialOptionRows(b, HL_OPTION(o.base), kStripHelp);
    b.degrees("heading-spread", HL_OPTION(o.heading_spread),
              {.help = "home and start headings = west + U(-spread, spread)"}, 0.0, 180.0);
    b.choice("world", HL_OPTION(o.world), {"clutter-lab", "clutter"},
             {.help = "clutter-lab (screens as in the paper's Fig. 6) or clutter (two wall-to-wall barriers)",
              .source = "Fang & Lyons 2018 Fig. 6"});
    return t;
  }();
  return table;
}

}  // namespace hl
