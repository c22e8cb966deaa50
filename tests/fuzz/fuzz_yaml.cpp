// YAML metadata: BoB's OpenCV FileStorage YAML, the native dataset.yaml and the side-file
// readers (intrinsics, depth encodings, spacings, OpenCV matrices).
#include <cstddef>
#include <cstdint>
#include <string>

#include "util/errors.h"
#include "dataset/import_bob.h"
#include "dataset/import_opencv_yaml.h"
#include "dataset/import_side_yaml.h"
#include "dataset/native_format.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)hl::parseBobMetadata(text, "database_metadata.yaml");
  } catch (const hl::DatasetError&) {
  }
  try {
    (void)hl::parseNativeYaml(text, "dataset.yaml");
  } catch (const hl::DatasetError&) {
  }
  const hl::YamlCtx y{"side.yaml"};
  YAML::Node root;
  try {
    root = hl::parseOpenCvYaml(text, y);
  } catch (const hl::DatasetError&) {
    return 0;
  }
  if (!root.IsMap()) return 0;
  const YAML::Node& r = root;  // read-only access, as the importers do
  // The importers hand these helpers only keys that exist (y.required or an if); so does this.
  auto attempt = [&](const char* key, auto&& f) {
    if (!r[key]) return;
    try {
      f();
    } catch (const hl::DatasetError&) {
    }
  };
  attempt("intrinsics", [&] { (void)hl::sideIntrinsics(y, r["intrinsics"], "intrinsics", true); });
  attempt("intrinsics", [&] { (void)hl::sideIntrinsics(y, r["intrinsics"], "intrinsics", false); });
  attempt("depth_encoding", [&] { (void)hl::sideDepth(y, r["depth_encoding"], "depth_encoding"); });
  attempt("spacing_m", [&] { (void)hl::sideSpacing(y, r["spacing_m"], "spacing_m"); });
  attempt("K", [&] { (void)hl::openCvMatrix(y, r["K"], "K", 3, 3); });
  attempt("flag", [&] { (void)hl::openCvBool(y, r["flag"], "flag"); });
  return 0;
}
