#include "snapshot_lookup.h"

#include <stdexcept>

namespace hl::cli {

const Snapshot& findSnapshot(const Dataset& ds, const std::string& id, const std::string& option) {
  if (const Snapshot* s = ds.find(id)) return *s;
  std::string some;
  for (size_t i = 0; i < ds.snapshots.size() && i < 5; ++i) some += (i ? ", " : "") + ds.snapshots[i].id;
  if (ds.snapshots.size() > 5) some += ", ...";
  throw std::invalid_argument(option + ": dataset " + ds.root.string() + " has no snapshot '" + id + "' (ids: " + some +
                              ")");
}

}  // namespace hl::cli
