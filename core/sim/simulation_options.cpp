#include "sim/simulation_options.h"

#include <algorithm>
#include <climits>
#include <stdexcept>
#include <tuple>

#include "sim/views.h"
#include "sim/world.h"
#include "util/option_builders.h"
#include "util/text_lists.h"
#include "util/yaml_util.h"

namespace hl {

namespace {

const std::vector<std::string> kViews{"strip", "pano", "rgbd", "omni"};

template <class W, class H>
auto sizeText(W width, H height) {
  return std::pair{[width, height](const SimulationOptions& o) {
                     return std::to_string(width(o)) + "x" + std::to_string(height(o));
                   },
                   [width, height](SimulationOptions& o, const std::string& text) {
                     std::tie(width(o), height(o)) = parseSizeText(text, 1, 16384);
                   }};
}

std::string viewsText(const SimulationOptions& o) { return joinItemList(o.views); }

void setViews(SimulationOptions& o, const std::string& text) {
  std::vector<std::string> views = parseItemList(text);
  for (const std::string& v : views)
    if (std::find(kViews.begin(), kViews.end(), v) == kViews.end())
      throw std::invalid_argument("unknown view '" + v + "' (strip, pano, rgbd, omni)");
  o.views = std::move(views);
}

}  // namespace

const OptionTable<SimulationOptions>& simulationOptionTable() {
  static const OptionTable<SimulationOptions> table = [] {
    OptionTable<SimulationOptions> t;
    OptionTableBuilder<SimulationOptions> b(t, "simulate");
    b.choice("world", HL_OPTION(o.world), worldNames(), {.help = "the synthetic world", .flag = "--world"});
    b.integer("seed", HL_OPTION(o.seed), {.help = "seed of the world's textures and of all noise", .flag = "--seed"}, 0,
              LLONG_MAX);
    b.text("name", HL_OPTION(o.name), {.help = "dataset name (empty: the output folder's name)", .flag = "--name"});
    b.textAs("views", viewsText, setViews, {.help = "comma-separated: strip, pano, rgbd, omni", .flag = "--views"});
    const auto [sf, sp] = sizeText(HL_OPTION(o.strip_width), HL_OPTION(o.strip_height));
    b.textAs("strip_size", sf, sp,
             {.help = "stereo-strip sub-image size WxH (5 sub-images)", .flag = "--strip-size", .unit = "px"});
    const auto [pf, pp] = sizeText(HL_OPTION(o.pano_width), HL_OPTION(o.pano_height));
    b.textAs("pano_size", pf, pp, {.help = "panorama size WxH", .flag = "--pano-size", .unit = "px"});
    const auto [rf, rp] = sizeText(HL_OPTION(o.rgbd_width), HL_OPTION(o.rgbd_height));
    b.textAs("rgbd_size", rf, rp, {.help = "RGB-D frame size WxH", .flag = "--rgbd-size", .unit = "px"});
    b.integer("omni_size", HL_OPTION(o.omni_size),
              {.help = "raw catadioptric image side", .flag = "--omni-size", .unit = "px"}, 16, 16384);
    b.textAs(
        "grid",
        [](const SimulationOptions& o) {
          return o.grid ? std::to_string(o.grid->first) + "x" + std::to_string(o.grid->second) : std::string();
        },
        [](SimulationOptions& o, const std::string& text) {
          if (text.empty()) return o.grid.reset();
          o.grid = parseSizeText(text, 1, 16384);
        },
        {.help = "grid of NXxNY cells (empty: none, or the world's own grid when no other layout is given)",
         .flag = "--grid"});
    b.textAs(
        "origin",
        [](const SimulationOptions& o) {
          return o.origin ? formatNumber(o.origin->first) + "," + formatNumber(o.origin->second) : std::string();
        },
        [](SimulationOptions& o, const std::string& text) {
          if (text.empty()) return o.origin.reset();
          const auto v = parseNumberList(text, 2, 2, "X,Y in m");
          o.origin = std::pair{v[0], v[1]};
        },
        {.help = "grid cell (0,0) position X,Y (empty: the grid centred in the open area)",
         .flag = "--origin",
         .unit = "m"});
    b.textAs(
        "spacing",
        [](const SimulationOptions& o) {
          return o.spacing_x == o.spacing_y ? formatNumber(o.spacing_x)
                                            : formatNumber(o.spacing_x) + "," + formatNumber(o.spacing_y);
        },
        [](SimulationOptions& o, const std::string& text) {
          const auto v = parseNumberList(text, 1, 2, "DX[,DY] in m");
          if (!(v[0] > 0) || !(v.back() > 0)) throw std::invalid_argument("must be positive, got '" + text + "'");
          o.spacing_x = v[0];
          o.spacing_y = v.back();
        },
        {.help = "grid spacing DX[,DY]", .flag = "--spacing", .unit = "m"});
    b.degrees("heading_deg", HL_OPTION(o.heading), {.help = "heading of grid and listed poses", .flag = "--heading"});
    b.degrees("roll_deg", HL_OPTION(o.roll), {.help = "roll of grid and route poses", .flag = "--roll"}, -90, 90);
    b.degrees("pitch_deg", HL_OPTION(o.pitch), {.help = "pitch of grid and route poses", .flag = "--pitch"}, -90, 90);
    b.text("route_name", HL_OPTION(o.route_name), {.help = "set name of the route snapshots", .flag = "--route-name"});
    b.degrees("imu_noise_deg", HL_OPTION(o.imu_noise),
              {.help = "IMU roll/pitch noise standard deviation", .flag = "--imu-noise"}, 0, 90);
    b.degrees("compass_noise_deg", HL_OPTION(o.compass_noise),
              {.help = "compass noise standard deviation", .flag = "--compass-noise"}, 0, 180);
    b.metres("sonar_noise_m", HL_OPTION(o.sonar_noise),
             {.help = "sonar noise standard deviation", .flag = "--sonar-noise"});
    b.integer("supersample", HL_OPTION(o.supersample),
              {.help = "antialiasing: NxN samples per pixel", .flag = "--supersample"}, 1, 16);
    b.integer("threads", HL_OPTION(o.threads),
              {.help = "render threads (0 = all cores); output does not depend on it", .flag = "--threads"}, 0, 4096);
    b.flag("grey", HL_OPTION(o.grey),
           {.help = "write 8-bit grey images instead of colour", .flag = "--grey,!--colour"});
    b.flag("no_depth", HL_OPTION(o.no_depth),
           {.help = "write no depth images (e.g. Bielefeld-like panorama grids)", .flag = "--no-depth,!--depth"});
    return t;
  }();
  return table;
}

SimulationRequest simulationRequest(const SimulationOptions& o) {
  SimulationRequest r;
  r.world = o.world;
  r.seed = o.seed;
  r.name = o.name;
  for (const std::string& v : o.views) {
    if (v == "strip") r.views.push_back(simStripSpec(o.strip_width, o.strip_height));
    if (v == "pano") r.views.push_back(simPanoramaSpec(o.pano_width, o.pano_height));
    if (v == "rgbd") r.views.push_back(simRgbdSpec(o.rgbd_width, o.rgbd_height));
    if (v == "omni") r.views.push_back(simOmniRawSpec(o.omni_size));
  }
  if (r.views.empty()) throw std::invalid_argument("--views: names no view (strip, pano, rgbd, omni)");
  r.grey = o.grey;
  r.no_depth = o.no_depth;
  r.use_world_grid = true;
  if (o.grid) {
    GridLayout g;
    std::tie(g.nx, g.ny) = *o.grid;
    g.spacing = {o.spacing_x, o.spacing_y};
    if (o.origin) {
      g.origin = {o.origin->first, o.origin->second};
      r.grid_origin_given = true;
    }
    r.grid = g;
  }
  r.heading = o.heading;
  r.roll = o.roll;
  r.pitch = o.pitch;
  r.route_name = o.route_name;
  r.noise = {o.imu_noise, o.compass_noise, o.sonar_noise};
  r.render = {o.supersample, o.threads};
  return r;
}

}  // namespace hl
