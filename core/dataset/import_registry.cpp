#include "dataset/import_registry.h"

#include "dataset/import_bielefeld.h"
#include "dataset/import_bob.h"
#include "dataset/import_euroc.h"
#include "dataset/import_omni.h"
#include "dataset/import_pan_stack.h"
#include "dataset/import_rgbd_poses.h"
#include "dataset/import_stereo.h"
#include "dataset/import_tum.h"
#include "dataset/native_format.h"

namespace hl {

namespace {

Dataset loadNative(const std::filesystem::path& dir, const LoadOptions&) { return loadNativeDataset(dir); }

}  // namespace

const std::vector<Importer>& importers() {
  // Folders marked by a file of their own come first; the Bielefeld test (any <i>_<j>.pgm) last.
  static const std::vector<Importer> table = {
      {"native", "HomingLab native dataset (dataset.yaml + snapshots.csv)", isNativeDataset, loadNative},
      {"bob", "BoB robotics ImageDatabase, grid or route (database_entries.csv)", isBobDatabase, loadBobDatabase},
      {"pan-stack", "pan-stacked stereo/RGB-D grid (panstack.yaml)", isPanStackDatabase, loadPanStackDatabase,
       decodePanStack, checkPanStackFiles},
      {"omni-raw", "raw catadioptric images unwrapped to panoramas (omni.yaml)", isOmniDataset, loadOmniDataset,
       decodeOmni, checkOmniFiles},
      {"tum-rgbd", "TUM RGB-D sequence (rgb.txt, depth.txt)", isTumDataset, loadTumDataset},
      {"euroc", "EuRoC/ASL camera with IMU (cam0/data.csv, imu0/data.csv)", isEurocDataset, loadEurocDataset},
      {"rgbd-poses", "RGB-D frames with a pose file (color/, depth/, pose.txt)", isRgbdPosesDataset,
       loadRgbdPosesDataset},
      {"stereo-pair", "rectified stereo pairs (left/right), depth by SGBM", isStereoPairDataset, loadStereoPairDataset,
       decodeStereoPair, checkStereoPairFiles},
      {"bielefeld", "Bielefeld-style panorama grid (<i>_<j>.pgm)", isBielefeldDatabase, loadBielefeldDatabase},
  };
  return table;
}

const Importer* findImporter(const std::string& name) {
  for (const auto& i : importers())
    if (name == i.name) return &i;
  return nullptr;
}

}  // namespace hl
