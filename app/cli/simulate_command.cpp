// hominglab-cli simulate: render a synthetic dataset in a named world and write it in the
// native format. Interrupted runs leave nothing behind (NativeWriter's partial folder).
#include <chrono>

#include <opencv2/imgproc.hpp>
#include <ostream>

#include "commands.h"
#include "util/errors.h"
#include "dataset/native_format.h"
#include "geometry/angles.h"
#include "parse.h"
#include "sim/random.h"
#include "sim/render.h"
#include "sim/sensors.h"
#include "sim/views.h"
#include "sim/world.h"

namespace hl::cli {

namespace {

struct PlannedPose {
  std::string id, set;
  Pose pose;
  std::optional<GridCell> cell;
  std::optional<double> timestamp;
};

// "[NAME=]X,Y,HEADING[,ROLL,PITCH]" (metres, degrees).
PlannedPose parsePoseSpec(const std::string& text, const std::string& option, const std::string& default_id) {
  PlannedPose p;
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
    const World world = makeWorld(world_name, seed);
    Dataset meta;
    meta.name = name.empty() ? std::filesystem::path(out).filename().string() : name;
    meta.description =
        "simulated in world '" + world_name + "' by hominglab-cli simulate, seed " + std::to_string(seed);
    for (size_t start = 0; start <= views_text.size();) {
      const size_t comma = std::min(views_text.find(',', start), views_text.size());
      const std::string v = views_text.substr(start, comma - start);
      start = comma + 1;
      if (v == "strip") {
        const auto [w, h] = parseSize(strip_size, "--strip-size");
        meta.views.push_back(simStripSpec(w, h));
      } else if (v == "pano") {
        const auto [w, h] = parseSize(pano_size, "--pano-size");
        meta.views.push_back(simPanoramaSpec(w, h));
      } else if (v == "rgbd") {
        const auto [w, h] = parseSize(rgbd_size, "--rgbd-size");
        meta.views.push_back(simRgbdSpec(w, h));
      } else if (v == "omni") {
        meta.views.push_back(simOmniRawSpec(omni_size));
      } else {
        throw CLI::ValidationError("--views", "unknown view '" + v + "' (strip, pano, rgbd, omni)");
      }
    }

    for (auto& v : meta.views) {
      if (!no_depth) continue;
      if (v.kind == ViewKind::StereoStrip || v.kind == ViewKind::Rgbd)
        throw CLI::ValidationError("--no-depth", "view '" + v.name + "' (" + toString(v.kind) + ") needs depth");
      v.depth.kind = DepthEncoding::Kind::None;
    }

    std::vector<PlannedPose> plan;
    for (size_t k = 0; k < homes.size(); ++k) {
      auto p = parsePoseSpec(homes[k], "--home", k == 0 ? "home" : "home-" + std::to_string(k));
      p.set = kSetHome;
      plan.push_back(p);
    }
    const bool default_grid = grid_text.empty() && route.empty() && poses.empty() && world.grid.has_value();
    if (!grid_text.empty() || default_grid) {
      GridLayout g;
      if (default_grid) {
        g = *world.grid;
      } else {
        const auto [nx, ny] = parseSize(grid_text, "--grid");
        const auto sp = parseNumbers(spacing_text, "--spacing", 1, 2);
        g.nx = nx;
        g.ny = ny;
        g.spacing = {sp[0], sp.size() > 1 ? sp[1] : sp[0]};
        if (!(g.spacing.x() > 0) || !(g.spacing.y() > 0)) throw CLI::ValidationError("--spacing", "must be positive");
        if (!origin_text.empty()) {
          const auto o = parseNumbers(origin_text, "--origin", 2, 2);
          g.origin = {o[0], o[1]};
        } else {
          g.origin =
              world.open_area.center() - 0.5 * Eigen::Vector2d((nx - 1) * g.spacing.x(), (ny - 1) * g.spacing.y());
        }
      }
      meta.grid = g;
      for (int j = 0; j < g.ny; ++j)
        for (int i = 0; i < g.nx; ++i) {
          PlannedPose p;
          p.id = "g_" + std::to_string(i) + "_" + std::to_string(j);
          p.set = kSetCurrent;
          p.cell = GridCell{i, j};
          const Eigen::Vector2d xy = g.position(*p.cell);
          p.pose.x = xy.x();
          p.pose.y = xy.y();
          p.pose.heading = wrap(deg2rad(heading_deg));
          p.pose.tilt = {deg2rad(roll_deg), deg2rad(pitch_deg)};
          plan.push_back(p);
        }
    }
    for (size_t k = 0; k < route.size(); ++k) {
      auto p = parsePoseSpec(route[k], "--route", "r_" + std::to_string(k));
      if (p.pose.tilt.roll == 0 && p.pose.tilt.pitch == 0) p.pose.tilt = {deg2rad(roll_deg), deg2rad(pitch_deg)};
      p.set = route_name;
      p.timestamp = double(k);
      plan.push_back(p);
    }
    for (size_t k = 0; k < poses.size(); ++k) {
      auto p = parsePoseSpec(poses[k], "--pose", "p_" + std::to_string(k));
      p.set = kSetCurrent;
      plan.push_back(p);
    }
    if (plan.empty()) throw CLI::ValidationError("layout", "nothing to render: give --grid, --route, --pose or --home");

    NativeWriter writer(out, meta, force);
    const SensorNoise noise{deg2rad(imu_noise), deg2rad(compass_noise), sonar_noise};
    const RenderOptions ropt{supersample, threads};
    const auto t0 = std::chrono::steady_clock::now();
    for (size_t k = 0; k < plan.size(); ++k) {
      if (io.cancel && io.cancel->load()) {
        io.err << "\ninterrupted: nothing written to " << out << "\n";
        return kExitInterrupted;
      }
      const PlannedPose& p = plan[k];
      Rng rng(hashCombine(seed, k));
      Snapshot s;
      s.id = p.id;
      s.set = p.set;
      s.ground_truth = p.pose;
      s.imu = simulateImu(p.pose, noise, rng);
      s.compass = simulateCompass(p.pose, noise, rng);
      s.sonar = simulateSonar(world, p.pose, meta.sonar, noise, rng);
      s.cell = p.cell;
      s.timestamp = p.timestamp;
      std::vector<View> views;
      for (const auto& spec : meta.views) {
        View v = render(world, spec, p.pose, ropt);
        if (grey) cv::cvtColor(v.image, v.image, cv::COLOR_BGR2GRAY);
        views.push_back(std::move(v));
      }
      writer.add(std::move(s), views);
      if (!quiet) {
        const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        io.err << "\rsimulate: " << (k + 1) << "/" << plan.size() << " snapshots, " << static_cast<int>(secs) << " s"
               << std::flush;
      }
    }
    if (io.cancel && io.cancel->load()) {
      io.err << "\ninterrupted: nothing written to " << out << "\n";
      return kExitInterrupted;
    }
    writer.commit();
    if (!quiet) io.err << "\n";
    io.out << "wrote " << plan.size() << " snapshots to " << out << "\n";
    return kExitOk;
  } catch (...) {
    return reportException(app.get_name(), io);
  }
}

}  // namespace hl::cli
