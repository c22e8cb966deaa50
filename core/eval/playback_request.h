#pragma once
// One playback run as a value: where (a synthetic world or a grid database),
// home and start, the view, the world's noise and rendering, and the runner's options; how
// to set it up (environment and home observation), and its JSON (run.json's "options"), to
// and from. `hominglab-cli playback` and the GUI's Playback dialog both fill one of these;
// a saved run is rebuilt from its JSON.
//
//   hl::PlaybackRequest r;  r.world = "lab";  r.home = {0, 0, 0};  r.start = {1.5, 0, 0};
//   r.options.method = "rhsv";  hl::applyNamedPreset("table-4.1", r.options.homing);
//   hl::PlaybackSetup s = hl::setUpPlayback(r, nullptr);
//   hl::PlaybackRun run = hl::runPlayback(*s.environment, s.home, s.home_pose, r.start, r.options, &cache, ctx);
//   std::string options = hl::playbackRequestJson(r, s, "hominglab-cli 1.0");
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>

#include "dataset/dataset.h"
#include "geometry/pose.h"
#include "playback/environment.h"
#include "playback/playback.h"
#include "sim/views.h"

namespace hl {

// The home's sensor noise comes from its own stream, so that it is not the same draw as the
// first view's (runPlayback seeds its Rng with the seed itself).
inline constexpr unsigned long long kHomeNoiseStream = 0x686f6d65;  // "home"

struct PlaybackRequest {
  std::string world;  // a synthetic world (worldNames()); "" = a grid database
  unsigned long long world_seed = 1;
  std::string view = "strip";  // world: the rendered view, strip, pano or rgbd
  std::string view_size;       // world: rendered size "WxH", "" = playbackViewSize(view)
  // world: sensor noise, supersampling (1: none, so each step renders quickly), threads, robot radius
  WorldEnvironmentOptions world_options = [] {
    WorldEnvironmentOptions o;
    o.render.supersample = 1;
    return o;
  }();
  std::string home_id;                // grid database: the home snapshot (its ground truth is home)
  Pose home, start;                   // world: both poses; grid database: the start
  std::string home_text, start_text;  // as the user gave them, recorded in the JSON ("" = the poses)
  std::string preset;                 // recorded in the JSON
  PlaybackOptions options;            // grid database: options.features.view names its view ("" = first)
};

// A bad request: `field` names what is wrong ("home", "start", "view", "view_size", "world").
struct PlaybackRequestError : std::invalid_argument {
  PlaybackRequestError(std::string f, const std::string& message)
      : std::invalid_argument(f + ": " + message), field(std::move(f)), what_only(message) {}
  std::string field, what_only;
};

// "160x120" for the strip (each of its 5 sub-images), "360x75" for pano, "320x240" for rgbd:
// small views keep a step near 0.2 s.
std::string playbackViewSize(const std::string& kind);
// A world's view spec by kind and size "WxH" ("" = the default); PlaybackRequestError otherwise.
ViewSpec playbackViewSpec(const std::string& kind, const std::string& size);

struct PlaybackSetup {
  std::shared_ptr<const Dataset> dataset;  // grid runs: the environment reads it (declared first: outlives it)
  std::shared_ptr<const Environment> environment;
  Observation home;  // the home view and sensors (world: drawn from the home noise stream)
  Pose home_pose;
};

// The environment and the home observation. `dataset`: the grid database (required when the
// request names no world). Throws PlaybackRequestError for poses inside obstacles or outside
// the grid, an unknown home id or view; std::invalid_argument for invalid options.
PlaybackSetup setUpPlayback(const PlaybackRequest& r, std::shared_ptr<const Dataset> dataset);

// run.json's "options": what made the run, flat keys that saved-run readers and scripts use,
// plus "all", every option of the tables (playback, motion, extractor, match, the homing
// sections), so that the run can be rebuilt exactly.
std::string playbackRequestJson(const PlaybackRequest& r, const PlaybackSetup& s, const std::string& program);
// The inverse, for saved runs: world, view, view size, noise, supersampling, seed, home id and
// dataset folder from the flat keys, every option from "all" when present. Missing keys keep
// their defaults; wrong types throw hl::DatasetError naming `file` and the key.
PlaybackRequest playbackRequestFromJson(const std::string& json, const std::filesystem::path& file,
                                        std::filesystem::path* dataset = nullptr);

}  // namespace hl
