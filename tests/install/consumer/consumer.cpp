// Uses the installed HomingLab core: loads a dataset, computes one pair's homing vector with a
// method and prints it with its error against ground truth.
//   consumer DATASET HOME CURRENT METHOD
#include <cmath>
#include <cstdio>
#include <exception>

#include "dataset/load.h"
#include "hominglab/version.h"
#include "pipeline/compare_pair.h"

int main(int argc, char** argv) {
  if (argc != 5) {
    std::fprintf(stderr, "usage: consumer DATASET HOME CURRENT METHOD\n");
    return 2;
  }
  try {
    const hl::Dataset ds = hl::loadDataset(argv[1]);
    const hl::Snapshot* home = ds.find(argv[2]);
    const hl::Snapshot* current = ds.find(argv[3]);
    if (!home || !current) {
      std::fprintf(stderr, "consumer: no snapshot %s or %s\n", argv[2], argv[3]);
      return 2;
    }
    const hl::PairComparison c =
        hl::comparePair(ds, *home, *current, hl::FeatureOptions{}, nullptr, {argv[4]}, hl::HomingOptions{});
    const hl::MethodResult& r = c.results.at(0);
    std::printf("hominglab %s\nsnapshots %zu\nmethod %s\nok %d\ndirection_deg %.3f\n", hl::kVersion,
                ds.snapshots.size(), r.method.c_str(), r.vector.ok() ? 1 : 0, r.vector.direction * 180.0 / M_PI);
    if (r.errors && r.errors->direction) std::printf("error_deg %.3f\n", *r.errors->direction * 180.0 / M_PI);
    return r.vector.ok() ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "consumer: %s\n", e.what());
    return 1;
  }
}
