#include "dataset/load_option_table.h"

#include <cmath>
#include <stdexcept>

#include "dataset/load.h"
#include "util/csv.h"
#include "util/option_builders.h"
#include "util/text_lists.h"
#include "util/yaml_util.h"

namespace hl {

namespace {

std::string intrinsicsText(const LoadOptions& o) {
  if (!o.intrinsics) return "";
  const auto& k = *o.intrinsics;
  return formatNumber(k.fx) + "," + formatNumber(k.fy) + "," + formatNumber(k.cx) + "," + formatNumber(k.cy);
}

void setIntrinsics(LoadOptions& o, const std::string& text) {
  if (text.empty()) return o.intrinsics.reset();
  const auto v = parseNumberList(text, 4, 4, "FX,FY,CX,CY in px");
  if (!(v[0] > 0) || v[1] == 0)
    throw std::invalid_argument("expected FX,FY,CX,CY in px with a positive FX and a non-zero FY, got '" + text + "'");
  o.intrinsics = LoadIntrinsics{v[0], v[1], v[2], v[3]};
}

}  // namespace

const OptionTable<LoadOptions>& loadOptionTable() {
  static const OptionTable<LoadOptions> table = [] {
    OptionTable<LoadOptions> t;
    OptionTableBuilder<LoadOptions> b(t, "load");
    std::vector<std::string> formats{"auto"};
    for (const auto& f : datasetFormats()) formats.push_back(f);
    b.choice("format", HL_OPTION(o.format), formats,
             {.help = "force a format instead of detecting it", .flag = "--format"});
    b.optionalPositive("spacing_m", HL_OPTION(o.spacing_m),
                       {.help = "bielefeld: grid cell spacing (empty: grid.yaml)", .flag = "--spacing", .unit = "m"});
    b.textAs("intrinsics", intrinsicsText, setIntrinsics,
             {.help = "rgbd-poses, tum-rgbd, stereo-pair, euroc: FX,FY,CX,CY; FY < 0 when image rows run upwards "
                      "(ICL-NUIM) (empty: camera.yaml or stereo.yaml)",
              .flag = "--intrinsics",
              .unit = "px"});
    b.optionalPositive("depth_scale_m", HL_OPTION(o.depth_scale_m),
                       {.help = "rgbd-poses, tum-rgbd: metres per depth unit (empty: the format's)",
                        .flag = "--depth-scale",
                        .unit = "m"});
    b.optionalPositive("baseline_m", HL_OPTION(o.baseline_m),
                       {.help = "stereo-pair: baseline (empty: stereo.yaml)", .flag = "--baseline", .unit = "m"});
    b.number("max_time_gap_s", HL_OPTION(o.max_time_gap_s),
             {.help = "tum-rgbd, euroc: largest time gap when pairing", .flag = "--max-gap", .unit = "s"}, 1e-9);
    b.text("imu_axes", HL_OPTION(o.imu_axes),
           {.help = "tum-rgbd, euroc: sensor axes giving robot x,y,z, e.g. z,-x,-y (empty: the format's)",
            .flag = "--imu-axes"});
    b.flag("imu_from_truth", HL_OPTION(o.imu_from_truth),
           {.help = "use the ground-truth roll and pitch as the IMU reading (recordings without an IMU)",
            .flag = "--imu-from-truth,!--no-imu-from-truth"});
    b.flag("compass_from_truth", HL_OPTION(o.compass_from_truth),
           {.help = "use the ground-truth heading as the compass (grid and route databases, whose views share a "
                    "known heading)",
            .flag = "--compass-from-truth,!--no-compass-from-truth"});
    b.flag("rotate_views", HL_OPTION(o.rotate_views),
           {.help = "turn every panorama by a random whole number of columns, its true heading and compass with it",
            .flag = "--rotate-views,!--no-rotate-views"});
    b.integer("rotate_seed", HL_OPTION(o.rotate_seed), {.help = "seed of --rotate-views", .flag = "--rotate-seed"}, 0,
              std::numeric_limits<int>::max());
    b.flag("ignore_compass", HL_OPTION(o.ignore_compass),
           {.help = "drop the dataset's compass readings, so that no method has a compass",
            .flag = "--ignore-compass,!--no-ignore-compass"});
    return t;
  }();
  return table;
}

}  // namespace hl
