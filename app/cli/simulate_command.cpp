// hominglab-cli simulate: render a synthetic dataset in a named world and write it in the
// native format. Interrupted runs leave nothing behind (NativeWriter's partial folder).
#include <chrono>

#include <ostream>

#include "commands.h"
#include "geometry/angles.h"
#include "jobs/parallel.h"
#include "option_flags.h"
#include "parse.h"
#include "progress.h"
#include "sim/simulate_dataset.h"
#include "sim/simulation_options.h"

namespace hl::cli {

namespace {

// "[NAME=]X,Y,HEADING[,ROLL,PITCH]" (metres, degrees).
SimulatedPose parsePoseSpec(const std::string& text, const std::string& option, const std::string& default_id) {
  SimulatedPose p;
  std::string body = text;
  p.id = default_id;
  if (const auto eq = text.find('='); eq != std::string::npos) {
    p.id = text.substr(0, eq);
    body = text.substr(eq + 1);
  }
  const auto v = parseNumbers(body, option, 3, 5);
  p.pose.x = v[0];
  p.pose.y = v[1];
  p.pose.heading = wrap(deg2rad(v[2]));
  if (v.size() > 3) p.pose.tilt.roll = deg2rad(v[3]);
  if (v.size() > 4) p.pose.tilt.pitch = deg2rad(v[4]);
  return p;
}

}  // namespace

int runSimulate(const std::vector<std::string>& args, Io io) {
  CLI::App app{
      "Render a synthetic dataset with exact ground truth and write it in the native format.\n"
      "Layouts: --grid (cells), --route (waypoints in order) and --pose (listed poses); --home adds\n"
      "home snapshots. Same options and seed give the same bytes at any thread count."};
  app.name(args.empty() ? "simulate" : args[0]);
  std::string out;
  std::vector<std::string> homes, route, poses;
  bool force = false, quiet = false;
  SimulationOptions o;
  OptionFlags flags;
  flags.add(app, simulationOptionTable(), o);
  flags.addSet(app);
  app.add_option("--out,-o", out, "output dataset folder")->required();
  app.add_option("--route", route, "route waypoint X,Y,HEADING[,ROLL,PITCH] (repeat, in order)");
  app.add_option("--pose", poses, "listed pose [ID=]X,Y,HEADING[,ROLL,PITCH] (repeat), set 'current'");
  app.add_option("--home", homes, "home pose [ID=]X,Y,HEADING[,ROLL,PITCH] (repeat), set 'home'");
  app.add_flag("--force", force, "replace an existing output folder");
  app.add_flag("--quiet,-q", quiet, "no progress on stderr");
  if (auto rc = parseArgs(app, args, io)) return *rc;

  try {
    flags.apply();
    const ThreadBudget budget(o.threads);
    SimulationRequest r = simulationRequest(o);
    for (size_t k = 0; k < homes.size(); ++k)
      r.homes.push_back(parsePoseSpec(homes[k], "--home", k == 0 ? "home" : "home-" + std::to_string(k)));
    for (size_t k = 0; k < route.size(); ++k)
      r.route.push_back(parsePoseSpec(route[k], "--route", "r_" + std::to_string(k)));
    for (size_t k = 0; k < poses.size(); ++k)
      r.poses.push_back(parsePoseSpec(poses[k], "--pose", "p_" + std::to_string(k)));
    Progress progress("simulate", io, quiet);
    reportStaleRemoved("simulate", out, io);
    const size_t n = simulateDataset(r, out, force, JobContext(io.cancel, progress.fn()));
    progress.done();
    io.out << "wrote " << n << " snapshots to " << out << "\n";
    return kExitOk;
  } catch (const Cancelled&) {
    io.err << "interrupted: nothing written to " << out << "\n";
    return kExitInterrupted;
  } catch (...) {
    return reportException(app.get_name(), io);
  }
}

}  // namespace hl::cli
