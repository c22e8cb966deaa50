#include "sim_views.h"

#include <map>
#include <mutex>
#include <sstream>

#include "sim/render.h"
#include "sim/world.h"

namespace hl::testing {

const View& simView(const std::string& world, const ViewSpec& spec, const Pose& pose) {
  static std::mutex mutex;
  static std::map<std::string, World> worlds;
  static std::map<std::string, View> views;
  std::ostringstream key;
  key.precision(17);
  key << world << '|' << spec.name << '|' << spec.imageSize().width << 'x' << spec.imageSize().height << '|' << pose.x
      << ',' << pose.y << ',' << pose.heading << ',' << pose.tilt.roll << ',' << pose.tilt.pitch << ',' << pose.z;
  std::lock_guard lock(mutex);
  if (auto it = views.find(key.str()); it != views.end()) return it->second;
  auto w = worlds.find(world);
  if (w == worlds.end()) w = worlds.emplace(world, makeWorld(world)).first;
  return views.emplace(key.str(), render(w->second, spec, pose)).first->second;
}

}  // namespace hl::testing
