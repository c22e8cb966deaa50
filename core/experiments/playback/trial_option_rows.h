#pragma once
// The option rows every playback experiment shares (TrialOptions), added to the experiment's
// own table through an accessor of its TrialOptions member. Include only where a table is
// defined.
//
//   OptionTableBuilder<RhsvTiltOptions> b(t, "rhsv-tilt");
//   addTrialOptionRows(b, HL_OPTION(o.base), "WxH of each strip sub-image");

#include <climits>
#include <string>

#include "experiments/playback/playback_trials.h"
#include "features/extractor.h"
#include "homing/preset.h"
#include "util/option_builders.h"
#include "util/text_lists.h"

namespace hl {

template <class T, class Base>
void addTrialOptionRows(OptionTableBuilder<T>& b, Base base, const std::string& view_help) {
  b.integer(
      "trials", [base](auto& o) -> auto& { return base(o).trials; },
      {.help = "trials per condition", .source = "Fang & Lyons 2018: 10"}, 1, 100000);
  b.integer(
      "seed", [base](auto& o) -> auto& { return base(o).seed; },
      {.help = "base seed: trial t of every condition uses hashCombine(seed, t)"}, 0, LLONG_MAX);
  b.textAs(
      "view-size",
      [base](const T& o) { return std::to_string(base(o).view_width) + "x" + std::to_string(base(o).view_height); },
      [base](T& o, const std::string& text) {
        const auto [w, h] = parseSizeText(text, 16, 4096);
        base(o).view_width = w;
        base(o).view_height = h;
      },
      {.help = view_help, .unit = "px"});
  b.integer(
      "max-steps", [base](auto& o) -> auto& { return base(o).max_steps; },
      {.help = "homing steps (views) per run at most"}, 1, 100000);
  b.number(
      "motion-noise", [base](auto& o) -> auto& { return base(o).motion_noise; },
      {.help = "relative standard deviation of executed turns and drives"}, 0.0, 0.5);
  b.number(
      "reach-radius", [base](auto& o) -> auto& { return base(o).reach_radius; },
      {.help = "a run that stops closer than this to home reached it", .unit = "m"}, 1e-3, 100.0);
  b.text("preset", [base](auto& o) -> auto& { return base(o).preset; }, {.help = presetHelp() + ", for every run"});
  b.choice("features", [base](auto& o) -> auto& { return base(o).extractor; }, extractorNames(),
           {.help = "feature extractor of every run", .source = "Fang & Lyons 2018: sift"});
}

}  // namespace hl
