// The option tables are the one description of every option: no struct field is missing from
// them, and every field set to a non-default value survives the YAML, JSON and command-line
// round trips; fingerprints see exactly the fields that apply; docs/options.md is generated.
#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include <gtest/gtest.h>
#include <CLI/CLI.hpp>

#include "commands.h"
#include "dataset/load_option_table.h"
#include "eval/field_option_tables.h"
#include "experiments/bearing_only/bearing_only_fields_experiment.h"
#include "experiments/experiments.h"
#include "experiments/omni_structure/omni_structure_experiment.h"
#include "experiments/playback/rhsv_experiments.h"
#include "features/feature_option_tables.h"
#include "geometry/angles.h"
#include "homing/preset.h"
#include "homing/preset_fields.h"
#include "homing/registry.h"
#include "option_flags.h"
#include "playback/playback_option_table.h"
#include "sim/simulation_options.h"
#include "util/errors.h"
#include "util/option_json.h"
#include "util/option_yaml.h"

namespace hl {
namespace {

// Number of members of an aggregate: the most initialisers T{...} accepts (each converts to
// anything). A new member makes the count grow and the coverage test below fail until the
// table has a row for it.
struct Any {
  template <class U>
  operator U() const;  // NOLINT: implicit on purpose
};
template <class T, class... A>
constexpr int memberCount() {
  if constexpr (requires { T{A{}..., Any{}}; })
    return memberCount<T, A..., Any>();
  else
    return static_cast<int>(sizeof...(A));
}

template <class T>
int rowsIn(const OptionTable<T>& t, const std::string& section) {
  int n = 0;
  for (const auto& f : t) n += f.section == section;
  return n;
}

TEST(OptionTables, EveryStructFieldHasARow) {
  // Extractor and matcher: one row per member.
  EXPECT_EQ(memberCount<ExtractorOptions>(), 15);
  EXPECT_EQ(rowsIn(extractorOptionTable(), "extractor"), 15);
  EXPECT_EQ(memberCount<MatchOptions>(), 8);
  EXPECT_EQ(rowsIn(matchOptionTable(), "match"), 8);
  // PlaybackOptions: 12 rows plus homing, features (their own tables), motion (section
  // "motion", 3 rows) and keep_tracks (the GUI's internal switch, no option).
  EXPECT_EQ(memberCount<PlaybackOptions>(), 12 + 4);
  EXPECT_EQ(rowsIn(playbackOptionTable(), "playback"), 12);
  EXPECT_EQ(memberCount<MotionNoise>(), 3);
  EXPECT_EQ(rowsIn(playbackOptionTable(), "motion"), 3);
  // HomingOptions: one section per member.
  EXPECT_EQ(memberCount<HomingOptions>(), 14);
  EXPECT_EQ(static_cast<int>(presetSections().size()), 14);
  const auto& h = presetFields();
  // hsv: 8 own members (ransac aside) + RigidRansacOptions' 5.
  EXPECT_EQ(memberCount<HsvOptions>(), 9);
  EXPECT_EQ(memberCount<RigidRansacOptions>(), 5);
  EXPECT_EQ(rowsIn(h, "hsv"), 8 + 5);
  // rhsv: its hsv (13) + 4 own + the sonar histogram's 7.
  EXPECT_EQ(memberCount<RhsvOptions>(), 6);
  EXPECT_EQ(memberCount<SonarHistogramOptions>(), 7);
  EXPECT_EQ(rowsIn(h, "rhsv"), 13 + 4 + 7);
  EXPECT_EQ(memberCount<DidOptions>(), 5);  // did: the preparation's 4 rows + 4 own
  EXPECT_EQ(rowsIn(h, "did"), 4 + 4);
  EXPECT_EQ(memberCount<ArgyrosOptions>(), 3);
  EXPECT_EQ(rowsIn(h, "argyros"), 3);
  EXPECT_EQ(memberCount<GoedemeRansacOptions>(), 7);
  EXPECT_EQ(rowsIn(h, "goedeme-ransac"), 7);
  // goedeme-ekf: its RANSAC (7) + 3 own + the local map's 6 + the goal EKF's 2.
  EXPECT_EQ(memberCount<GoedemeEkfOptions>(), 6);
  EXPECT_EQ(memberCount<LocalMapEkfOptions>(), 6);
  EXPECT_EQ(memberCount<GoalEkfOptions>(), 2);
  EXPECT_EQ(rowsIn(h, "goedeme-ekf"), 7 + 3 + 6 + 2);
  EXPECT_EQ(memberCount<AlvOptions>(), 1);
  EXPECT_EQ(rowsIn(h, "alv"), 1);
  EXPECT_EQ(memberCount<PredSearchOptions>(), 5);
  EXPECT_EQ(rowsIn(h, "predsearch"), 5);
  // gradient: weighting is set by the method's name (grad-aw, grad-nw, grad-kw), not an option.
  EXPECT_EQ(memberCount<GradientOptions>(), 3);
  EXPECT_EQ(rowsIn(h, "gradient"), 2);
  // rigid: 4 own + RANSAC without HSV's two thresholds (unused by rigid) + the range noise's 3.
  EXPECT_EQ(memberCount<RigidOptions>(), 6);
  EXPECT_EQ(memberCount<RangeNoise>(), 3);
  EXPECT_EQ(rowsIn(h, "rigid"), 4 + 3 + 3);
}

// Every row's value changed from the default, each to a different in-range value; a Text
// field takes its value from `texts` (a test fails for one not listed there).
template <class T>
T perturbed(const OptionTable<T>& t, const std::map<std::string, std::string>& texts = {}) {
  T o;
  int k = 0;
  for (const auto& f : t) {
    const OptionValue v = f.get(o);
    ++k;
    switch (f.kind) {
      case OptionKind::Number:
      case OptionKind::Metres: {
        double d = std::get<double>(v) * 1.37 + 0.013 * k;
        if (d > f.hi) d = (std::get<double>(v) + f.hi) / 2;  // inside the range, and not the default
        f.set(o, d);
        break;
      }
      case OptionKind::Degrees: f.set(o, deg2rad(12.345 + 0.1 * k)); break;
      case OptionKind::Integer: {
        long long i = std::get<long long>(v) + 1 + k % 3;
        if (i > f.max) i = std::get<long long>(v) - 1;
        f.set(o, i);
        break;
      }
      case OptionKind::Flag: f.set(o, !std::get<bool>(v)); break;
      case OptionKind::Choice: {
        const auto& c = f.choices;
        const auto at = std::find(c.begin(), c.end(), std::get<std::string>(v));
        f.set(o, c[(static_cast<size_t>(at - c.begin()) + 1) % c.size()]);
        break;
      }
      case OptionKind::Text: {
        const auto it = texts.find(f.name());
        if (it == texts.end()) {
          ADD_FAILURE() << f.name() << ": no other text given for this field";
          break;
        }
        f.set(o, it->second);
        break;
      }
    }
  }
  for (const auto& f : t) EXPECT_NE(formatOptionValue(f, f.get(o)), formatOptionValue(f, f.get(T{}))) << f.name();
  return o;
}

template <class T>
void expectSame(const OptionTable<T>& t, const T& a, const T& b, const std::string& via) {
  for (const auto& f : t) EXPECT_EQ(f.get(a), f.get(b)) << f.name() << " via " << via;
}

// The command line that sets every field of `o`: dedicated flags where there are, else --set;
// with `all_set`, --set for every field.
template <class T>
std::vector<std::string> commandLine(const OptionTable<T>& t, const T& o, bool all_set) {
  std::vector<std::string> args;
  for (const auto& f : t) {
    const std::string text = formatOptionValue(f, f.get(o));
    if (all_set || f.flag.empty()) {
      args.push_back("--set");
      args.push_back(f.name() + "=" + text);
    } else if (f.kind == OptionKind::Flag) {
      // "--on,!--off": the first name for true, the first negated one for false
      std::stringstream names(f.flag);
      std::string name, on, off;
      while (std::getline(names, name, ',')) {
        if (name[0] != '!' && on.empty()) on = name;
        if (name[0] == '!' && off.empty()) off = name.substr(1);
      }
      EXPECT_FALSE(on.empty() || off.empty()) << f.name() << ": a flag needs both names";
      args.push_back(text == "true" ? on : off);
    } else {
      args.push_back(f.flag + "=" + text);
    }
  }
  return args;
}

template <class T>
void expectRoundTrips(const OptionTable<T>& t, const std::map<std::string, std::string>& texts = {}) {
  const T p = perturbed(t, texts);
  const OptionValues values = optionValues(t, p);
  {
    const YamlCtx y{"options.yaml"};
    T back;
    applyOptionsYaml(t, y.parse(optionsYamlText(values)), y, back);
    expectSame(t, p, back, "YAML");
  }
  {
    T back;
    applyOptionsJson(t, nlohmann::ordered_json::parse(optionsJson(values).dump()), "run.json", back);
    expectSame(t, p, back, "JSON");
  }
  for (const bool all_set : {false, true}) {
    T back;
    CLI::App app;
    cli::OptionFlags flags;
    flags.add(app, t, back);
    flags.addSet(app);
    std::vector<std::string> args = commandLine(t, p, all_set);
    std::reverse(args.begin(), args.end());  // CLI11 parses a reversed vector
    ASSERT_NO_THROW(app.parse(args)) << "all_set " << all_set;
    flags.apply();
    expectSame(t, p, back, all_set ? "--set" : "flags");
  }
}

TEST(OptionTables, EveryFieldSurvivesYamlJsonAndCommandLine) {
  expectRoundTrips(extractorOptionTable());
  expectRoundTrips(matchOptionTable());
  expectRoundTrips(playbackOptionTable());
  expectRoundTrips(presetFields());
  EXPECT_EQ(memberCount<LoadOptions>(), 12);
  EXPECT_EQ(loadOptionTable().size(), 12u);
  expectRoundTrips(loadOptionTable(), {{"load.spacing_m", "0.3"},
                                       {"load.intrinsics", "500,501,320.5,240"},
                                       {"load.depth_scale_m", "0.001"},
                                       {"load.baseline_m", "0.12"},
                                       {"load.imu_axes", "z,-x,-y"}});
}

TEST(OptionTables, FieldAndReturnRatioRoundTrip) {
  EXPECT_EQ(memberCount<GridFieldOptions>(), 6);  // methods, threads, shard (K/N: shard and shards) + homing, features
  EXPECT_EQ(fieldOptionTable().size(), 3u);
  expectRoundTrips(fieldOptionTable(), {{"field.methods", "alv,grad-nw"}, {"field.shard", "2/3"}});
  EXPECT_EQ(memberCount<ReturnRatioOptions>(), 3);
  expectRoundTrips(
      returnRatioOptionTable(),
      {{"return_ratio.step_m", "0.25"}, {"return_ratio.radius_m", "0.4"}, {"return_ratio.max_steps", "7"}});
  GridFieldOptions o;
  EXPECT_THROW(setOptionText(fieldOptionTable(), o, "field.methods", "alv,nope"), std::invalid_argument);
  EXPECT_THROW(setOptionText(fieldOptionTable(), o, "field.shard", "3/2"), std::invalid_argument);
  setOptionText(fieldOptionTable(), o, "field.methods", "all");
  EXPECT_EQ(o.methods, drivableMethodNames());  // all but ridf, which has no direction
}

TEST(OptionTables, SimulationOptionsRoundTrip) {
  // 22 rows over 26 members: each size row holds a width and a height, spacing DX and DY.
  EXPECT_EQ(memberCount<SimulationOptions>(), 26);
  EXPECT_EQ(simulationOptionTable().size(), 22u);
  expectRoundTrips(simulationOptionTable(), {{"simulate.name", "mine"},
                                             {"simulate.views", "pano,rgbd"},
                                             {"simulate.strip_size", "160x120"},
                                             {"simulate.pano_size", "360x75"},
                                             {"simulate.rgbd_size", "320x240"},
                                             {"simulate.grid", "3x4"},
                                             {"simulate.origin", "-1,0.5"},
                                             {"simulate.spacing", "0.25,0.5"},
                                             {"simulate.route_name", "path"}});
  SimulationOptions o;
  EXPECT_THROW(setOptionText(simulationOptionTable(), o, "simulate.views", "pano,fisheye"), std::invalid_argument);
  EXPECT_THROW(setOptionText(simulationOptionTable(), o, "simulate.spacing", "0,1"), std::invalid_argument);
  o.views.clear();
  EXPECT_THROW(simulationRequest(o), std::invalid_argument);
}

TEST(OptionTables, WorldEnvironmentOptionsRoundTrip) {
  // noise (3) + render (2) + the robot's radius, height and collision step.
  EXPECT_EQ(memberCount<WorldEnvironmentOptions>(), 5);
  EXPECT_EQ(memberCount<SensorNoise>(), 3);
  EXPECT_EQ(memberCount<RenderOptions>(), 2);
  EXPECT_EQ(worldEnvironmentOptionTable().size(), 3u + 2u + 3u);
  expectRoundTrips(worldEnvironmentOptionTable());
}

TEST(OptionTables, RouteFollowOptionsRoundTrip) {
  EXPECT_EQ(memberCount<RouteFollowOptions>(), 5);  // one row per member
  EXPECT_EQ(routeOptionTable().size(), 5u);
  expectRoundTrips(routeOptionTable());
}

TEST(OptionTables, LoadTextFieldsRejectBadTextAndEmptyUnsets) {
  const auto& t = loadOptionTable();
  LoadOptions o;
  setOptionText(t, o, "load.spacing_m", "0.3");
  EXPECT_EQ(o.spacing_m, 0.3);
  setOptionText(t, o, "load.spacing_m", "");
  EXPECT_FALSE(o.spacing_m.has_value());
  EXPECT_THROW(setOptionText(t, o, "load.spacing_m", "-1"), std::invalid_argument);
  EXPECT_THROW(setOptionText(t, o, "load.intrinsics", "1,2,3"), std::invalid_argument);
  EXPECT_THROW(setOptionText(t, o, "load.intrinsics", "0,2,3,4"), std::invalid_argument);
  EXPECT_THROW(setOptionText(t, o, "load.format", "nope"), DatasetError);
}

// Other valid texts for an experiment's Text fields.
std::map<std::string, std::string> experimentTexts(const std::string& name) {
  return {{name + ".view-size", "161x121"},
          {name + ".preset", "table-4.1-printed"},
          {name + ".methods", "alv"},
          {name + ".sweeps", bearingOnlySweepNames().back()}};
}

// An experiment's options survive YAML, JSON and --set, and its own arguments (what the
// experiment command and the journals hold) read back to the same values.
template <class T>
void expectExperimentRoundTrips(const OptionTable<T>& t, const std::string& name, T (*read)(const ExperimentArgs&)) {
  SCOPED_TRACE(name);
  const auto texts = experimentTexts(name);
  expectRoundTrips(t, texts);
  const T p = perturbed(t, texts);
  ExperimentArgs a;
  for (const auto& f : t) {
    EXPECT_EQ(f.section, name);
    a.values[f.key] = formatOptionValue(f, f.get(p));
  }
  expectSame(t, p, read(a), "experiment arguments");
  const Experiment* e = findExperiment(name);
  ASSERT_NE(e, nullptr);
  ASSERT_EQ(e->options.size(), t.size());  // the registry's options are the table's rows
  for (size_t i = 0; i < t.size(); ++i) EXPECT_EQ(e->options[i].first, &t[i]);
}

TEST(OptionTables, EveryExperimentOptionRoundTrips) {
  expectExperimentRoundTrips(rhsvTiltOptionTable(), "rhsv-tilt", &rhsvTiltOptions);
  expectExperimentRoundTrips(rhsvClutterOptionTable(), "rhsv-clutter", &rhsvClutterOptions);
  expectExperimentRoundTrips(omniStructureOptionTable(), "omni-structure", &omniStructureOptions);
  expectExperimentRoundTrips(bearingOnlyFieldsOptionTable(), "bon-fields", &bearingOnlyFieldsOptions);
}

TEST(OptionTables, ExperimentOptionErrorsNameTheFlag) {
  const Experiment* e = findExperiment("rhsv-tilt");
  ASSERT_NE(e, nullptr);
  for (const auto& [key, text] : std::vector<std::pair<std::string, std::string>>{
           {"view-size", "160by120"}, {"roll", "61"}, {"starts", "sideways"}, {"trials", "0"}, {"preset", "nope"}}) {
    ExperimentArgs a = defaultArgs(*e);
    a.values[key] = text;
    try {
      rhsvTiltOptions(a);
      ADD_FAILURE() << key << "=" << text << " accepted";
    } catch (const std::invalid_argument& ex) {
      EXPECT_EQ(std::string(ex.what()).rfind("--" + key + ":", 0), 0u) << ex.what();
    }
  }
}

TEST(OptionTables, BadValuesAreUsageErrorsNamingTheField) {
  MatchOptions m;
  struct Case {
    std::vector<std::string> args;
    const char* message;
  };
  for (const Case& c : {Case{{"--ratio=2"}, "must be in 0 to 1"}, Case{{"--matcher=knn"}, "bf, flann"},
                        Case{{"--set", "match.seed=-1"}, "match.seed: must be between 0 and"},
                        Case{{"--set", "match.nothing=1"}, "unknown option 'match.nothing' (known: match.matcher"},
                        Case{{"--set", "ratio"}, "expected SECTION.KEY=VALUE"}}) {
    CLI::App app;
    cli::OptionFlags flags;
    flags.add(app, matchOptionTable(), m);
    flags.addSet(app);
    std::vector<std::string> args(c.args.rbegin(), c.args.rend());
    try {
      app.parse(args);
      ADD_FAILURE() << "accepted " << c.args.back();
    } catch (const CLI::ValidationError& e) {
      EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << e.what();
    }
  }
}

TEST(OptionTables, OrderIsDefaultsThenPresetThenFlags) {
  HomingOptions h;
  CLI::App app;
  cli::OptionFlags flags;
  flags.add(app, presetFields(), h, /*dedicated=*/false);
  flags.addSet(app);
  std::vector<std::string> args{"hsv.g_a=0.5", "--set"};
  app.parse(args);
  applyNamedPreset("table-4.1", h);  // sets g_a 0.9
  EXPECT_TRUE(flags.given("hsv.g_a"));
  EXPECT_FALSE(flags.given("hsv.g_d"));
  flags.apply();
  EXPECT_EQ(h.hsv.g_a, 0.5);
  EXPECT_EQ(h.hsv.g_d, 0.9);  // the preset's, untouched by the command line
}

// Perturbing one field changes the fingerprint exactly when the field applies.
TEST(OptionTables, CacheKeysSeeExactlyTheFieldsThatApply) {
  const auto& t = extractorOptionTable();
  for (const std::string& name : extractorNames()) {
    ExtractorOptions base;
    base.name = name;
    const ExtractorOptions all = perturbed(t);
    for (const auto& f : t) {
      if (f.key == "name") continue;
      ExtractorOptions o = base;
      f.set(o, f.get(all));
      EXPECT_EQ(o.key() != base.key(), f.appliesTo(base)) << name << " " << f.name();
      EXPECT_EQ(optionsFingerprint(t, o) != optionsFingerprint(t, base), f.appliesTo(base)) << name << " " << f.name();
    }
  }
  const auto& mt = matchOptionTable();
  for (const char* matcher : {"bf", "flann"})
    for (const char* geometric : {"none", "epipolar"}) {
      MatchOptions base;
      base.matcher = matcher;
      base.geometric = geometric;
      const MatchOptions all = perturbed(mt);
      for (const auto& f : mt) {
        if (f.key == "matcher" || f.key == "geometric") continue;
        MatchOptions o = base;
        f.set(o, f.get(all));
        EXPECT_EQ(o.key() != base.key(), f.appliesTo(base)) << matcher << " " << geometric << " " << f.name();
      }
    }
}

TEST(OptionTables, FieldFingerprintSeesEveryOptionOfItsMethod) {
  const HomingOptions all = perturbed(presetFields());
  for (const char* method :
       {"hsv", "rhsv", "argyros", "goedeme-ransac", "goedeme-ekf", "alv", "predsearch", "grad-kw", "rigid"}) {
    const std::string section = methodInfo(method).options;
    for (const auto& f : presetFields()) {
      HomingOptions o;
      f.set(o, f.get(all));
      EXPECT_EQ(methodOptionsFingerprint(method, o) != methodOptionsFingerprint(method, HomingOptions{}),
                f.section == section)
          << method << " " << f.name();
    }
  }
}

TEST(OptionTables, EveryRowIsDocumented) {
  const auto check = [](const OptionSpec& f) {
    EXPECT_FALSE(f.help.empty()) << f.name();
    EXPECT_FALSE(f.source.empty()) << f.name();
    EXPECT_EQ(f.kind == OptionKind::Choice, !f.choices.empty()) << f.name();
  };
  for (const auto& f : extractorOptionTable()) check(f);
  for (const auto& f : matchOptionTable()) check(f);
  for (const auto& f : playbackOptionTable()) check(f);
  for (const auto& f : presetFields()) check(f);
}

TEST(OptionTables, DocsOptionsMdIsTheGeneratedReference) {
  const char* root = std::getenv("HOMINGLAB_SOURCE_ROOT");
  ASSERT_NE(root, nullptr);
  std::ifstream in(std::string(root) + "/docs/options.md");
  ASSERT_TRUE(in) << "docs/options.md is missing: hominglab-cli options --markdown > docs/options.md";
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), cli::optionsReferenceMarkdown())
      << "regenerate: hominglab-cli options --markdown > docs/options.md";
}

}  // namespace
}  // namespace hl
