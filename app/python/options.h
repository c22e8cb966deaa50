#pragma once
// Options from Python, by the names files and --set use ("match.ratio", "hsv.g_a"), given as a
// dict, or as keyword arguments written section__key (match__ratio=0.8, goedeme_ekf__... for
// the section goedeme-ekf). Values are Python numbers, bools, strings or lists, read as the
// option's text (degrees for _deg keys), so they are checked exactly as in a file.
#include <pybind11/pybind11.h>

#include <string>

#include "dataset/import_options.h"
#include "eval/playback_request.h"
#include "eval/route_world.h"
#include "homing/homing_options.h"
#include "pipeline/pair_matching.h"

namespace hl::py {

struct PyOptions {
  FeatureOptions features;
  HomingOptions homing;
};

// `preset` (a built-in name or a file, "" = none) first, then `options`, then `kwargs`.
// Throws std::invalid_argument (ValueError) naming an unknown option with the known ones.
PyOptions readOptions(const pybind11::object& options, const pybind11::kwargs& kwargs, const std::string& preset = "");

// The same for a playback: playback.*, motion.*, world.*, the feature and homing options.
void readPlaybackOptions(const pybind11::object& options, const pybind11::kwargs& kwargs, const std::string& preset,
                         PlaybackRequest& r);

// The same for route following: route.*, world.* and the homing options (ridf.* compares).
void readRouteOptions(const pybind11::object& options, const pybind11::kwargs& kwargs, RouteWorldRequest& r,
                      HomingOptions& homing);

// Load options by their keys without the section ("spacing", "intrinsics", ...).
LoadOptions readLoadOptions(const std::string& format, const pybind11::kwargs& kwargs);

// A Python value as an option's text: True -> "true", [1, 2] -> "1,2", 0.5 -> "0.5".
std::string optionValueText(const pybind11::handle& value);

}  // namespace hl::py
