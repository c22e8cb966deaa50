// hominglab-cli simulate: render a synthetic dataset in a named world and write it in the
// native format. Interrupted runs leave nothing behind (NativeWriter's partial folder).
#include <chrono>

#include <ostream>
#include <tuple>

#include "commands.h"
#include "geometry/angles.h"
#include "parse.h"
#include "sim/simulate_dataset.h"
#include "sim/views.h"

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
  std::string world_name = "lab", out, name, views_text = "strip", strip_size = "320x240", pano_size = "720x150",
              rgbd_size = "640x480", grid_text, origin_text, spacing_text = "0.5", route_name = "route";
  int omni_size = 480, supersample = 2, threads = 0;
  uint64_t seed = 1;
  double heading_deg = 0, roll_deg = 0, pitch_deg = 0, imu_noise = 0, compass_noise = 0, sonar_noise = 0;
  std::vector<std::string> homes, route, poses;
  bool force = false, quiet = false, grey = false, no_depth = false;
  app.add_option("--world", world_name, "lab, clutter, clutter-lab, field or room-grid")->capture_default_str();
  app.add_option("--out,-o", out, "output dataset folder")->required();
  app.add_option("--name", name, "dataset name (default: the output folder's name)");
  app.add_option("--views", views_text, "comma-separated: strip, pano, rgbd, omni")->capture_default_str();
  app.add_option("--strip-size", strip_size, "stereo-strip sub-image size WxH (5 sub-images)")->capture_default_str();
  app.add_option("--pano-size", pano_size, "panorama size WxH")->capture_default_str();
  app.add_option("--rgbd-size", rgbd_size, "RGB-D frame size WxH")->capture_default_str();
  app.add_option("--omni-size", omni_size, "raw catadioptric image side")->capture_default_str();
  app.add_option("--grid", grid_text,
                 "grid of NXxNY cells (room-grid defaults to its 10x17 grid if no layout is given)");
  app.add_option("--origin", origin_text, "grid cell (0,0) position X,Y in m (default: centred in the open area)");
  app.add_option("--spacing", spacing_text, "grid spacing DX[,DY] in m")->capture_default_str();
  app.add_option("--heading", heading_deg, "heading of grid and listed poses, degrees")->capture_default_str();
  app.add_option("--roll", roll_deg, "roll of grid and route poses, degrees")->capture_default_str();
  app.add_option("--pitch", pitch_deg, "pitch of grid and route poses, degrees")->capture_default_str();
  app.add_option("--route", route, "route waypoint X,Y,HEADING[,ROLL,PITCH] (repeat, in order)");
  app.add_option("--route-name", route_name, "set name of the route snapshots")->capture_default_str();
  app.add_option("--pose", poses, "listed pose [ID=]X,Y,HEADING[,ROLL,PITCH] (repeat), set 'current'");
  app.add_option("--home", homes, "home pose [ID=]X,Y,HEADING[,ROLL,PITCH] (repeat), set 'home'");
  app.add_option("--imu-noise", imu_noise, "IMU roll/pitch noise standard deviation, degrees")->capture_default_str();
  app.add_option("--compass-noise", compass_noise, "compass noise standard deviation, degrees")->capture_default_str();
  app.add_option("--sonar-noise", sonar_noise, "sonar noise standard deviation, m")->capture_default_str();
  app.add_option("--seed", seed, "seed of the world's textures and of all noise")->capture_default_str();
  app.add_option("--supersample", supersample, "antialiasing: NxN samples per pixel")
      ->capture_default_str()
      ->check(CLI::Range(1, 8));
  app.add_option("--threads", threads, "render threads (0 = all cores); output does not depend on it")
      ->capture_default_str();
  app.add_flag("--grey", grey, "write 8-bit grey images instead of colour");
  app.add_flag("--no-depth", no_depth, "write no depth images (e.g. Bielefeld-like panorama grids)");
  app.add_flag("--force", force, "replace an existing output folder");
  app.add_flag("--quiet,-q", quiet, "no progress on stderr");
  if (auto rc = parseArgs(app, args, io)) return *rc;

  try {
    SimulationRequest r;
    r.world = world_name;
    r.seed = seed;
    r.name = name;
    for (const std::string& v : splitList(views_text)) {
      if (v == "strip") {
        const auto [w, h] = parseSize(strip_size, "--strip-size");
        r.views.push_back(simStripSpec(w, h));
      } else if (v == "pano") {
        const auto [w, h] = parseSize(pano_size, "--pano-size");
        r.views.push_back(simPanoramaSpec(w, h));
      } else if (v == "rgbd") {
        const auto [w, h] = parseSize(rgbd_size, "--rgbd-size");
        r.views.push_back(simRgbdSpec(w, h));
      } else if (v == "omni") {
        r.views.push_back(simOmniRawSpec(omni_size));
      } else {
        throw CLI::ValidationError("--views", "unknown view '" + v + "' (strip, pano, rgbd, omni)");
      }
    }
    if (r.views.empty()) throw CLI::ValidationError("--views", "names no view (strip, pano, rgbd, omni)");
    r.grey = grey;
    r.no_depth = no_depth;
    for (size_t k = 0; k < homes.size(); ++k)
      r.homes.push_back(parsePoseSpec(homes[k], "--home", k == 0 ? "home" : "home-" + std::to_string(k)));
    r.use_world_grid = true;
    if (!grid_text.empty()) {
      GridLayout g;
      std::tie(g.nx, g.ny) = parseSize(grid_text, "--grid");
      const auto sp = parseNumbers(spacing_text, "--spacing", 1, 2);
      g.spacing = {sp[0], sp.size() > 1 ? sp[1] : sp[0]};
      if (!(g.spacing.x() > 0) || !(g.spacing.y() > 0)) throw CLI::ValidationError("--spacing", "must be positive");
      if (!origin_text.empty()) {
        const auto o = parseNumbers(origin_text, "--origin", 2, 2);
        g.origin = {o[0], o[1]};
        r.grid_origin_given = true;
      }
      r.grid = g;
    }
    r.heading = deg2rad(heading_deg);
    r.roll = deg2rad(roll_deg);
    r.pitch = deg2rad(pitch_deg);
    for (size_t k = 0; k < route.size(); ++k)
      r.route.push_back(parsePoseSpec(route[k], "--route", "r_" + std::to_string(k)));
    r.route_name = route_name;
    for (size_t k = 0; k < poses.size(); ++k)
      r.poses.push_back(parsePoseSpec(poses[k], "--pose", "p_" + std::to_string(k)));
    r.noise = {deg2rad(imu_noise), deg2rad(compass_noise), sonar_noise};
    r.render = {supersample, threads};
    const auto t0 = std::chrono::steady_clock::now();
    const JobContext ctx(io.cancel, [&](double, std::string_view what) {
      if (quiet) return;
      const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      io.err << "\rsimulate: " << what << ", " << static_cast<int>(secs) << " s" << std::flush;
    });
    const size_t n = simulateDataset(r, out, force, ctx);
    if (!quiet) io.err << "\n";
    io.out << "wrote " << n << " snapshots to " << out << "\n";
    return kExitOk;
  } catch (const Cancelled&) {
    io.err << "\ninterrupted: nothing written to " << out << "\n";
    return kExitInterrupted;
  } catch (...) {
    return reportException(app.get_name(), io);
  }
}

}  // namespace hl::cli
