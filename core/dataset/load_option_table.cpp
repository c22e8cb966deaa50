#include "dataset/load_option_table.h"

#include <cmath>
#include <stdexcept>

#include "dataset/load.h"
#include "util/csv.h"
#include "util/option_builders.h"
#include "util/yaml_util.h"

namespace hl {

namespace {

// An optional positive number as text: "" = unset.
template <class Member>
auto optionalPositive(Member member) {
  return std::pair{[member](const LoadOptions& o) {
                     const auto& v = member(o);
                     return v ? formatNumber(*v) : std::string();
                   },
                   [member](LoadOptions& o, const std::string& text) {
                     if (text.empty()) {
                       member(o).reset();
                       return;
                     }
                     const auto v = parseNumber(text);
                     if (!v || !(*v > 0)) throw std::invalid_argument("expected a positive number, got '" + text + "'");
                     member(o) = *v;
                   }};
}

std::string intrinsicsText(const LoadOptions& o) {
  if (!o.intrinsics) return "";
  const auto& k = *o.intrinsics;
  return formatNumber(k.fx) + "," + formatNumber(k.fy) + "," + formatNumber(k.cx) + "," + formatNumber(k.cy);
}

void setIntrinsics(LoadOptions& o, const std::string& text) {
  if (text.empty()) {
    o.intrinsics.reset();
    return;
  }
  std::vector<double> v;
  size_t start = 0;
  while (true) {
    const size_t comma = text.find(',', start);
    const std::string item = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const auto d = parseNumber(item);
    if (!d) throw std::invalid_argument("expected FX,FY,CX,CY in px, got '" + text + "'");
    v.push_back(*d);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (v.size() != 4 || !(v[0] > 0) || !(v[1] > 0))
    throw std::invalid_argument("expected FX,FY,CX,CY in px with positive FX and FY, got '" + text + "'");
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
    const auto [sf, sp] = optionalPositive(HL_OPTION(o.spacing_m));
    b.textAs("spacing_m", sf, sp,
             {.help = "bielefeld: grid cell spacing (empty: grid.yaml)", .flag = "--spacing", .unit = "m"});
    b.textAs("intrinsics", intrinsicsText, setIntrinsics,
             {.help = "rgbd-poses, tum-rgbd, stereo-pair, euroc: FX,FY,CX,CY (empty: camera.yaml or stereo.yaml)",
              .flag = "--intrinsics",
              .unit = "px"});
    const auto [df, dp] = optionalPositive(HL_OPTION(o.depth_scale_m));
    b.textAs("depth_scale_m", df, dp,
             {.help = "rgbd-poses, tum-rgbd: metres per depth unit (empty: the format's)",
              .flag = "--depth-scale",
              .unit = "m"});
    const auto [bf, bp] = optionalPositive(HL_OPTION(o.baseline_m));
    b.textAs("baseline_m", bf, bp,
             {.help = "stereo-pair: baseline (empty: stereo.yaml)", .flag = "--baseline", .unit = "m"});
    b.number("max_time_gap_s", HL_OPTION(o.max_time_gap_s),
             {.help = "tum-rgbd, euroc: largest time gap when pairing", .flag = "--max-gap", .unit = "s"}, 1e-9);
    b.text("imu_axes", HL_OPTION(o.imu_axes),
           {.help = "tum-rgbd, euroc: sensor axes giving robot x,y,z, e.g. z,-x,-y (empty: the format's)",
            .flag = "--imu-axes"});
    return t;
  }();
  return table;
}

}  // namespace hl
