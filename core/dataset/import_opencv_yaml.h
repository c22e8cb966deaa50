#pragma once
// YAML written by OpenCV's cv::FileStorage ("%YAML:1.0", "!!opencv-matrix" tags), read with
// yaml-cpp. The directive is not YAML 1.2 syntax and the tags are unknown to yaml-cpp, so both
// are blanked out (same length, so line and column numbers in errors stay right).
//
//   hl::YamlCtx y{dir / "database_metadata.yaml"};
//   YAML::Node root = hl::parseOpenCvYaml(text, y);
//   std::vector<double> k = hl::openCvMatrix(y, root["camera_matrix"], "camera_matrix", 3, 3);

#include <string>
#include <vector>

#include "util/yaml_util.h"

namespace hl {

YAML::Node parseOpenCvYaml(const std::string& text, const YamlCtx& y);

// A {rows, cols, dt, data} matrix node (or a plain list of rows * cols numbers), row-major.
std::vector<double> openCvMatrix(const YamlCtx& y, const YAML::Node& n, const std::string& field, int rows, int cols);

// OpenCV writes booleans as 0 and 1; yaml spellings true/false are accepted too.
bool openCvBool(const YamlCtx& y, const YAML::Node& n, const std::string& field);

}  // namespace hl
