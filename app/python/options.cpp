#include "options.h"

#include <functional>
#include <stdexcept>
#include <vector>

#include "dataset/load_option_table.h"
#include "features/feature_option_tables.h"
#include "homing/preset.h"
#include "homing/preset_fields.h"
#include "playback/playback_option_table.h"

namespace hl::py {

namespace {

namespace pyb = pybind11;

// The tables a call reads, each bound to the struct it sets: an option is found by name in
// the first table that has it.
struct Tables {
  std::vector<std::function<bool(const std::string&, const std::string&)>> set;
  std::vector<std::function<void(std::string&)>> names;
  std::vector<std::function<bool(const std::string&)>> has_section;

  template <class T>
  void add(const OptionTable<T>& table, T& target) {
    set.push_back([&table, &target](const std::string& name, const std::string& text) {
      for (const auto& f : table)
        if (f.name() == name) {
          setOptionText(table, target, name, text, "option " + name);
          return true;
        }
      return false;
    });
    names.push_back([&table](std::string& out) {
      for (const auto& f : table) out += (out.empty() ? "" : ", ") + f.name();
    });
    has_section.push_back([&table](const std::string& section) {
      for (const auto& f : table)
        if (f.section == section) return true;
      return false;
    });
  }

  void setOne(const std::string& name, const std::string& text) const {
    for (const auto& s : set)
      if (s(name, text)) return;
    std::string known;
    for (const auto& n : names) n(known);
    throw std::invalid_argument("unknown option '" + name + "' (known: " + known + ")");
  }

  // section__key, the section's '-' written '_' where Python names need it.
  std::string kwargName(const std::string& kw) const {
    const size_t at = kw.find("__");
    if (at == std::string::npos)
      throw std::invalid_argument("option keyword '" + kw +
                                  "': write section__key (match__ratio=0.8), or pass options={'match.ratio': 0.8}");
    std::string section = kw.substr(0, at);
    auto known = [this](const std::string& sec) {
      for (const auto& h : has_section)
        if (h(sec)) return true;
      return false;
    };
    if (!known(section)) {
      std::string dashed = section;
      for (char& c : dashed)
        if (c == '_') c = '-';
      if (known(dashed)) section = dashed;
    }
    return section + "." + kw.substr(at + 2);
  }

  void read(const pyb::object& options, const pyb::kwargs& kwargs) const {
    if (!options.is_none()) {
      if (!pyb::isinstance<pyb::dict>(options))
        throw std::invalid_argument("options must be a dict {'match.ratio': 0.8}");
      for (const auto& [k, v] : options.cast<pyb::dict>()) setOne(pyb::str(k).cast<std::string>(), optionValueText(v));
    }
    for (const auto& [k, v] : kwargs) setOne(kwargName(pyb::str(k).cast<std::string>()), optionValueText(v));
  }
};

}  // namespace

std::string optionValueText(const pyb::handle& value) {
  if (pyb::isinstance<pyb::bool_>(value)) return value.cast<bool>() ? "true" : "false";
  if (pyb::isinstance<pyb::str>(value)) return value.cast<std::string>();
  if (pyb::isinstance<pyb::list>(value) || pyb::isinstance<pyb::tuple>(value)) {
    std::string out;
    for (const auto& item : value) out += (out.empty() ? "" : ",") + optionValueText(item);
    return out;
  }
  if (value.is_none()) return "";
  return pyb::str(value).cast<std::string>();  // int, float: Python's shortest round-trip text
}

PyOptions readOptions(const pyb::object& options, const pyb::kwargs& kwargs, const std::string& preset) {
  PyOptions o;
  if (!preset.empty()) applyNamedPreset(preset, o.homing);
  Tables t;
  t.add(extractorOptionTable(), o.features.extractor);
  t.add(matchOptionTable(), o.features.match);
  t.add(presetFields(), o.homing);
  t.read(options, kwargs);
  if (const std::string e = o.features.check(); !e.empty()) throw std::invalid_argument("feature options: " + e);
  return o;
}

void readPlaybackOptions(const pyb::object& options, const pyb::kwargs& kwargs, const std::string& preset,
                         PlaybackRequest& r) {
  if (!preset.empty()) applyNamedPreset(preset, r.options.homing);
  r.preset = preset;
  Tables t;
  t.add(playbackOptionTable(), r.options);
  t.add(worldEnvironmentOptionTable(), r.world_options);
  t.add(extractorOptionTable(), r.options.features.extractor);
  t.add(matchOptionTable(), r.options.features.match);
  t.add(presetFields(), r.options.homing);
  t.read(options, kwargs);
  if (const std::string e = r.options.features.check(); !e.empty())
    throw std::invalid_argument("feature options: " + e);
}

void readRouteOptions(const pyb::object& options, const pyb::kwargs& kwargs, RouteWorldRequest& r,
                      HomingOptions& homing) {
  Tables t;
  t.add(routeOptionTable(), r.route);
  t.add(worldEnvironmentOptionTable(), r.world_options);
  t.add(presetFields(), homing);
  t.read(options, kwargs);
  r.ridf = homing.ridf;
}

LoadOptions readLoadOptions(const std::string& format, const pyb::kwargs& kwargs) {
  LoadOptions o;
  setOptionText(loadOptionTable(), o, "load.format", format, "format");
  for (const auto& [k, v] : kwargs) {
    const std::string name = "load." + pyb::str(k).cast<std::string>();
    bool found = false;
    for (const auto& f : loadOptionTable()) found = found || f.name() == name;
    if (!found) {
      std::string known;
      for (const auto& f : loadOptionTable()) known += (known.empty() ? "" : ", ") + f.key;
      throw std::invalid_argument("unknown load option '" + name.substr(5) + "' (known: " + known + ")");
    }
    setOptionText(loadOptionTable(), o, name, optionValueText(v), name);
  }
  return o;
}

}  // namespace hl::py
