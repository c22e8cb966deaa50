#pragma once
// EuRoC / ASL folders: cam0/data.csv ("#timestamp [ns],filename") with images in
// cam0/data/, cam0/sensor.yaml (intrinsics: [fu, fv, cu, cv], resolution: [w, h]; or
// --intrinsics) and imu0/data.csv, whose accelerometer gives each image's roll and pitch
// (mean of the samples within max_time_gap_s; axes "z,-y,x" unless --imu-axes, see
// import_imu.h). A `mono` view (bearings only; distortion is not modelled). Ids are the
// nanosecond timestamps; one route set named after the folder.
//
//   hl::Dataset ds = hl::loadDataset("MH_01_easy/mav0");

#include <filesystem>

#include "dataset/dataset.h"
#include "dataset/import_options.h"

namespace hl {

bool isEurocDataset(const std::filesystem::path& dir);
Dataset loadEurocDataset(const std::filesystem::path& dir, const LoadOptions& options);

}  // namespace hl
