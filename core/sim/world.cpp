#include "sim/world.h"

#include <stdexcept>

#include "util/random.h"

namespace hl {

namespace {
int addMaterial(World& w, const Material& m) {
  w.materials.push_back(m);
  return static_cast<int>(w.materials.size()) - 1;
}
}  // namespace

int World::addRect(const Eigen::Vector3d& origin, const Eigen::Vector3d& u_axis, const Eigen::Vector3d& v_axis,
                   double u_len, double v_len, const Material& m) {
  Rect r;
  r.origin = origin;
  r.u_axis = u_axis.normalized();
  r.v_axis = (v_axis - v_axis.dot(r.u_axis) * r.u_axis).normalized();
  r.normal = r.u_axis.cross(r.v_axis);
  r.u_len = u_len;
  r.v_len = v_len;
  if (!r.normal.allFinite() || !(r.normal.norm() > 0.5) || !(u_len > 0) || !(v_len > 0))
    throw std::invalid_argument("addRect: axes must span a plane and lengths be positive");
  r.surface = addMaterial(*this, m);
  rects.push_back(r);
  return r.surface;
}

int World::addBox(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, const Material& m) {
  if (!(lo.array() < hi.array()).all()) throw std::invalid_argument("addBox: need lo < hi on every axis");
  Box b;
  b.lo = lo;
  b.hi = hi;
  b.surface = addMaterial(*this, m);
  boxes.push_back(b);
  return b.surface;
}

int World::addCylinder(const Eigen::Vector2d& centre, double radius, double z_min, double z_max, const Material& m) {
  if (!(radius > 0) || !(z_min < z_max)) throw std::invalid_argument("addCylinder: need radius > 0, z_min < z_max");
  Cylinder c;
  c.centre = centre;
  c.radius = radius;
  c.z_min = z_min;
  c.z_max = z_max;
  c.surface = addMaterial(*this, m);
  cylinders.push_back(c);
  return c.surface;
}

Material World::nextProcedural(double scale) const {
  return Material::procedural(hashCombine(seed, static_cast<uint64_t>(materials.size())), scale);
}

}  // namespace hl
