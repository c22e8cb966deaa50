#include "sim/simulate_dataset.h"

#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "dataset/native_format.h"
#include "util/random.h"

namespace hl {

namespace {

Dataset metaOf(const SimulationRequest& r, const std::filesystem::path& out) {
  Dataset meta;
  meta.name = r.name.empty() ? out.filename().string() : r.name;
  meta.description = r.description.empty() ? "simulated in world '" + r.world + "' by hominglab-cli simulate, seed " +
                                                 std::to_string(r.seed)
                                           : r.description;
  meta.views = r.views;
  for (auto& v : meta.views) {
    if (!r.no_depth) continue;
    if (v.kind == ViewKind::StereoStrip || v.kind == ViewKind::Rgbd)
      throw std::invalid_argument("--no-depth: view '" + v.name + "' (" + toString(v.kind) + ") needs depth");
    v.depth.kind = DepthEncoding::Kind::None;
  }
  return meta;
}

}  // namespace

std::vector<SimulatedPose> simulationPlan(const SimulationRequest& r, const World& world, Dataset* meta) {
  std::vector<SimulatedPose> plan;
  for (SimulatedPose p : r.homes) {
    p.set = kSetHome;
    plan.push_back(p);
  }
  const bool world_grid = r.use_world_grid && !r.grid && r.route.empty() && r.poses.empty() && world.grid;
  if (r.grid || world_grid) {
    GridLayout g = world_grid ? *world.grid : *r.grid;
    if (!world_grid && !r.grid_origin_given)
      g.origin =
          world.open_area.center() - 0.5 * Eigen::Vector2d((g.nx - 1) * g.spacing.x(), (g.ny - 1) * g.spacing.y());
    if (meta) meta->grid = g;
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        SimulatedPose p;
        p.id = "g_" + std::to_string(i) + "_" + std::to_string(j);
        p.set = kSetCurrent;
        p.cell = GridCell{i, j};
        const Eigen::Vector2d xy = g.position(*p.cell);
        p.pose.x = xy.x();
        p.pose.y = xy.y();
        p.pose.heading = wrap(r.heading);
        p.pose.tilt = {r.roll, r.pitch};
        plan.push_back(p);
      }
  }
  for (size_t k = 0; k < r.route.size(); ++k) {
    SimulatedPose p = r.route[k];
    if (p.pose.tilt.roll == 0 && p.pose.tilt.pitch == 0) p.pose.tilt = {r.roll, r.pitch};
    p.set = r.route_name;
    p.timestamp = double(k);
    plan.push_back(p);
  }
  for (SimulatedPose p : r.poses) {
    p.set = kSetCurrent;
    plan.push_back(p);
  }
  if (plan.empty()) throw std::invalid_argument("layout: nothing to render: give --grid, --route, --pose or --home");
  return plan;
}

size_t simulateDataset(const SimulationRequest& r, const std::filesystem::path& out, bool overwrite,
                       const JobContext& ctx) {
  const World world = makeWorld(r.world, r.seed);
  Dataset meta = metaOf(r, out);
  const std::vector<SimulatedPose> plan = simulationPlan(r, world, &meta);
  NativeWriter writer(out, meta, overwrite);
  for (size_t k = 0; k < plan.size(); ++k) {
    ctx.throwIfCancelled();
    const SimulatedPose& p = plan[k];
    Rng rng(hashCombine(r.seed, k));
    Snapshot s;
    s.id = p.id;
    s.set = p.set;
    s.ground_truth = p.pose;
    s.imu = simulateImu(p.pose, r.noise, rng);
    s.compass = simulateCompass(p.pose, r.noise, rng);
    s.sonar = simulateSonar(world, p.pose, meta.sonar, r.noise, rng);
    s.cell = p.cell;
    s.timestamp = p.timestamp;
    std::vector<View> views;
    for (const auto& spec : meta.views) {
      View v = render(world, spec, p.pose, r.render);
      if (r.grey) cv::cvtColor(v.image, v.image, cv::COLOR_BGR2GRAY);
      views.push_back(std::move(v));
    }
    writer.add(std::move(s), views);
    ctx.report(static_cast<double>(k + 1) / static_cast<double>(plan.size()),
               std::to_string(k + 1) + "/" + std::to_string(plan.size()) + " snapshots");
  }
  ctx.throwIfCancelled();
  writer.commit();
  return plan.size();
}

}  // namespace hl
