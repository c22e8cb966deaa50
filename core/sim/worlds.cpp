// The named worlds of docs/evaluation.md "Synthetic worlds". Geometry is fixed by hand (so the
// experiments see the same layout for every seed) except the field's landmarks; the seed
// drives every texture.
#include <cmath>
#include <stdexcept>

#include "geometry/angles.h"
#include "sim/world.h"
#include "util/random.h"

namespace hl {

namespace {

using Eigen::AlignedBox2d;
using Eigen::Vector2d;
using Eigen::Vector3d;

// Floor, ceiling and four walls of an axis-aligned room.
void addRoom(World& w, const AlignedBox2d& room, double height) {
  const Vector2d lo = room.min(), size = room.sizes();
  w.addRect({lo.x(), lo.y(), 0}, Vector3d::UnitX(), Vector3d::UnitY(), size.x(), size.y(), w.nextProcedural(1.0));
  w.addRect({lo.x(), lo.y(), height}, Vector3d::UnitX(), Vector3d::UnitY(), size.x(), size.y(), w.nextProcedural(1.2));
  const Vector2d hi = room.max();
  w.addRect({lo.x(), lo.y(), 0}, Vector3d::UnitX(), Vector3d::UnitZ(), size.x(), height, w.nextProcedural());
  w.addRect({lo.x(), hi.y(), 0}, Vector3d::UnitX(), Vector3d::UnitZ(), size.x(), height, w.nextProcedural());
  w.addRect({lo.x(), lo.y(), 0}, Vector3d::UnitY(), Vector3d::UnitZ(), size.y(), height, w.nextProcedural());
  w.addRect({hi.x(), lo.y(), 0}, Vector3d::UnitY(), Vector3d::UnitZ(), size.y(), height, w.nextProcedural());
}

// Two posters per wall, 1 cm proud of it: large, distinct landmarks with sharp borders.
void addPosters(World& w, const AlignedBox2d& room) {
  const Vector2d lo = room.min(), hi = room.max(), size = room.sizes();
  constexpr double kProud = 0.01;
  struct P {
    double along, z, width, height;  // fraction of the wall length, m, m, m
  };
  const P posters[4][2] = {{{0.18, 0.9, 1.0, 0.7}, {0.62, 0.5, 0.7, 1.1}},
                           {{0.30, 1.1, 0.9, 0.9}, {0.75, 0.7, 1.2, 0.6}},
                           {{0.22, 0.6, 0.8, 1.0}, {0.58, 1.2, 1.1, 0.7}},
                           {{0.40, 0.8, 1.3, 0.8}, {0.80, 0.4, 0.6, 0.9}}};
  for (int wall = 0; wall < 4; ++wall) {
    for (const P& p : posters[wall]) {
      const Material m = w.nextProcedural(0.5);
      switch (wall) {
        case 0:
          w.addRect({lo.x() + p.along * size.x(), lo.y() + kProud, p.z}, Vector3d::UnitX(), Vector3d::UnitZ(), p.width,
                    p.height, m);
          break;
        case 1:
          w.addRect({lo.x() + p.along * size.x(), hi.y() - kProud, p.z}, Vector3d::UnitX(), Vector3d::UnitZ(), p.width,
                    p.height, m);
          break;
        case 2:
          w.addRect({lo.x() + kProud, lo.y() + p.along * size.y(), p.z}, Vector3d::UnitY(), Vector3d::UnitZ(), p.width,
                    p.height, m);
          break;
        default:
          w.addRect({hi.x() - kProud, lo.y() + p.along * size.y(), p.z}, Vector3d::UnitY(), Vector3d::UnitZ(), p.width,
                    p.height, m);
          break;
      }
    }
  }
}

void addBox(World& w, double x0, double y0, double x1, double y1, double height, double scale = 1.0) {
  w.addBox({x0, y0, 0}, {x1, y1, height}, w.nextProcedural(scale));
}
void addCyl(World& w, double x, double y, double r, double height, double scale = 1.0) {
  w.addCylinder({x, y}, r, 0.0, height, w.nextProcedural(scale));
}

}  // namespace

// Room 9 m x 8 m x 2.8 m, open area [-2, 2]^2 m; furniture only outside it and clear of
// the strips |x| < 0.75 m where the clutter world puts its barriers.
World makeLabWorld(uint64_t seed) {
  World w;
  w.name = "lab";
  w.seed = seed;
  const AlignedBox2d room(Vector2d(-4.5, -4.0), Vector2d(4.5, 4.0));
  addRoom(w, room, 2.8);
  addPosters(w, room);
  addBox(w, 2.6, -3.9, 3.4, -3.3, 1.9);     // cabinet
  addBox(w, -3.8, -3.2, -2.6, -2.4, 0.75);  // table
  addBox(w, 2.5, 2.4, 3.1, 3.0, 0.6);       // crate
  addBox(w, -4.45, 0.5, -4.0, 2.3, 2.0);    // shelf
  addBox(w, 1.2, 3.3, 2.4, 3.95, 0.8);      // desk
  addBox(w, -1.6, -3.6, -1.0, -3.0, 0.45);  // low box
  addBox(w, 3.5, -2.2, 4.4, -1.2, 1.2);     // sideboard
  addCyl(w, -2.8, 2.9, 0.25, 0.7);          // bin
  addCyl(w, 3.6, 0.2, 0.3, 2.8);            // column, floor to ceiling
  addCyl(w, -3.2, -1.0, 0.35, 1.1);         // drum
  w.open_area = AlignedBox2d(Vector2d(-2, -2), Vector2d(2, 2));
  w.home_area = w.start_area = w.open_area;
  return w;
}

// Lab plus two interleaved 1 m high barriers, x = -0.5 (from the south wall to y = 0.8)
// and x = +0.5 (from y = -0.8 to the north wall): the only way from the start area
// (east) to the home area (west) is an S through the 0.9 m corridor between them, and
// no straight segment between the areas is free (barrier ends need a slope > 1.7).
World makeClutterWorld(uint64_t seed) {
  World w = makeLabWorld(seed);
  w.name = "clutter";
  w.addBox({-0.55, -4.0, 0}, {-0.45, 0.8, 1.0}, w.nextProcedural(0.8));
  w.addBox({0.45, -0.8, 0}, {0.55, 4.0, 1.0}, w.nextProcedural(0.8));
  w.home_area = AlignedBox2d(Vector2d(-1.9, -0.7), Vector2d(-1.1, 0.7));
  w.start_area = AlignedBox2d(Vector2d(1.1, -1.5), Vector2d(1.9, 1.5));
  return w;
}

// Fang & Lyons section 4.2 and Fig. 6: textured hardboard screens interleaved between an
// area of start locations and a much smaller goal area, in the lab room, so that no straight
// path and no direct view of the goal exists, while the room's walls, posters and ceiling
// stay visible above the screens. The paper gives no sizes; ours, with the reasoning:
// - Screens 1.22 m wide and 0.61 m high (a 4 ft x 8 ft hardboard sheet cut in four), 3 cm
//   thick, standing on the floor. The camera is 0.4 m up, so a screen hides the robot at
//   the goal (and the floor there) from any camera behind it, but only the lower part of
//   the view: from 0.5 m (the start area's edge) it hides elevations below
//   atan(0.21 / 0.5) = 23 degrees of the strip's +-26, from 1.5 m below 8 degrees (seen over
//   a screen 1.5 m away, walls 3 to 6 m away stay in view above 0.8 to 1.2 m, with their
//   posters and the furniture tops); the ceiling, 2.4 m above the camera, enters the view's
//   +26 degree edge 4.9 m away. From the start area the west wall is seen mainly through the
//   east row's gap, the side walls and the corners over the screens. The lab's own clutter world has 1 m barriers
//   instead, which hide nearly all of the room from its start area.
// - Goal area x in [-1.7, -1.3], y in [-0.2, 0.2] (0.4 m square); start area x in
//   [1.2, 1.8], y in [-1.2, 1.2] (nine times as large).
// - West row (x = -0.7): one screen across y in [-0.61, 0.61]. Every sight line from the
//   start area to the goal area crosses x = -0.7 within |y| <= 0.55, so none is free, and
//   no straight drive of the 0.25 m robot clears it (that needs |y| >= 0.86 there).
// - East row (x = +0.7): two screens, y in [-1.83, -0.61] and [0.61, 1.83], interleaved with
//   the west one, so the way home is an S: through the east gap (|y| < 0.61), along the
//   corridor between the rows, round a west screen end (or round the outside of the east
//   row). The rows are 1.4 m apart: from the start area's edge (x = 1.2) the west screen is
//   1.9 m away, beyond D0 = 1.5 m, so the sonar sees the gap as a valley until the robot is
//   0.4 m from it (with the rows 1 m apart the west screen filled the gap's direction within
//   D0 and RHSV never entered it).
//   With the gap in the east row the start area also sees, through it, the far wall above
//   the west screen: with the west row's gap lined up with the goal instead (a funnel), the
//   east screens ahead left HSV's eq. 4 distance at 0.16 m from 3.1 m away and every
//   method stopped by its stop rule in the start area (measured, README).
World makeClutterLabWorld(uint64_t seed) {
  World w = makeLabWorld(seed);
  w.name = "clutter-lab";
  constexpr double kHeight = 0.61, kHalfThick = 0.015, kWidth = 1.22;
  auto screen = [&](double x, double y0) {
    w.addBox({x - kHalfThick, y0, 0}, {x + kHalfThick, y0 + kWidth, kHeight}, w.nextProcedural(0.6));
  };
  screen(-0.7, -0.61);
  screen(0.7, -0.61 - kWidth);
  screen(0.7, 0.61);
  w.home_area = AlignedBox2d(Vector2d(-1.7, -0.2), Vector2d(-1.3, 0.2));
  w.start_area = AlignedBox2d(Vector2d(1.2, -1.2), Vector2d(1.8, 1.2));
  return w;
}

// Open ground (80 m square: every range from the open area stays below 65 m, inside the
// Depth16 range at 1 mm) under a sky; `landmarks` cylinders and boxes with centres uniform
// in bearing and U(5, 20) m from the origin, pushed out where needed so that no landmark
// surface is nearer than 5 m, and not overlapping each other.
World makeFieldWorld(uint64_t seed, int landmarks) {
  World w;
  w.name = "field";
  w.seed = seed;
  w.sky = true;
  w.addRect({-40, -40, 0}, Vector3d::UnitX(), Vector3d::UnitY(), 80, 80, w.nextProcedural(1.5));
  Rng rng(hashCombine(seed, 0xf1e1dULL));
  struct Placed {
    Vector2d c;
    double r;
  };
  std::vector<Placed> placed;
  for (int k = 0; k < landmarks; ++k) {
    for (int attempt = 0; attempt < 100; ++attempt) {
      const double bearing = rng.uniform(0, kTwoPi);
      double dist = rng.uniform(5.0, 20.0);
      const bool cylinder = rng.uniform() < 0.6;
      const double a = cylinder ? rng.uniform(0.3, 0.9) : rng.uniform(0.3, 1.0);
      const double b = cylinder ? a : rng.uniform(0.3, 1.0);
      const double height = cylinder ? rng.uniform(1.0, 4.0) : rng.uniform(0.8, 3.0);
      const double reach = std::hypot(a, cylinder ? 0.0 : b);  // footprint radius
      dist = std::max(dist, 5.0 + reach);
      const Vector2d c(dist * std::cos(bearing), dist * std::sin(bearing));
      bool overlaps = false;
      for (const auto& p : placed) overlaps = overlaps || (p.c - c).norm() < p.r + reach + 0.3;
      if (overlaps && attempt + 1 < 100) continue;
      placed.push_back({c, reach});
      if (cylinder)
        w.addCylinder(c, a, 0.0, height, w.nextProcedural(2.0));
      else
        w.addBox({c.x() - a, c.y() - b, 0}, {c.x() + a, c.y() + b, height}, w.nextProcedural(2.0));
      break;
    }
  }
  // Inside the 5 m circle: 7 m x 7 m (corners at 4.95 m).
  w.open_area = AlignedBox2d(Vector2d(-3.5, -3.5), Vector2d(3.5, 3.5));
  w.home_area = w.start_area = w.open_area;
  return w;
}

// Room 6.4 m x 9 m x 2.7 m with the 10 x 17 grid at 0.3 m centred in it (origin
// (-1.35, -2.4), covering 2.7 m x 4.8 m); furniture at least 0.6 m from the grid.
World makeRoomGridWorld(uint64_t seed) {
  World w;
  w.name = "room-grid";
  w.seed = seed;
  const AlignedBox2d room(Vector2d(-3.2, -4.5), Vector2d(3.2, 4.5));
  addRoom(w, room, 2.7);
  addPosters(w, room);
  addBox(w, -3.15, -3.0, -2.4, -1.2, 0.75);  // desk along the west wall
  addBox(w, -3.15, 1.0, -2.6, 2.6, 1.8);     // cupboard
  addBox(w, 2.3, -4.45, 3.15, -3.8, 1.1);    // cabinet
  addBox(w, 2.4, 0.4, 3.15, 1.9, 0.75);      // desk along the east wall
  addBox(w, -1.0, 3.6, 0.6, 4.45, 0.9);      // sideboard at the north wall
  addBox(w, 2.5, 3.3, 3.0, 3.8, 0.5);        // box
  addCyl(w, -2.5, 3.7, 0.3, 1.3);            // plant pot
  addCyl(w, 2.6, -1.6, 0.25, 0.6);           // bin
  addCyl(w, -1.8, -3.9, 0.2, 2.7);           // pipe, floor to ceiling
  GridLayout g;
  g.nx = 10;
  g.ny = 17;
  g.spacing = {0.3, 0.3};
  g.origin = {-1.35, -2.4};
  w.grid = g;
  w.open_area = AlignedBox2d(Vector2d(-1.35, -2.4), Vector2d(1.35, 2.4));
  w.home_area = w.start_area = w.open_area;
  return w;
}

std::vector<std::string> worldNames() { return {"lab", "clutter", "clutter-lab", "field", "room-grid"}; }

World makeWorld(const std::string& name, uint64_t seed) {
  if (name == "lab") return makeLabWorld(seed);
  if (name == "clutter") return makeClutterWorld(seed);
  if (name == "clutter-lab") return makeClutterLabWorld(seed);
  if (name == "field") return makeFieldWorld(seed);
  if (name == "room-grid") return makeRoomGridWorld(seed);
  std::string list;
  for (const auto& n : worldNames()) list += (list.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown world '" + name + "' (valid: " + list + ")");
}

}  // namespace hl
