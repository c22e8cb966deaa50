#include "homing/registry.h"

#include <stdexcept>

#include "homing/goedeme_ekf.h"

namespace hl {

std::vector<std::string> methodNames() {
  return {"hsv",        "rhsv",    "argyros", "goedeme-ransac", "goedeme-ekf", "alv",
          "predsearch", "grad-aw", "grad-nw", "grad-kw",        "rigid"};
}

namespace {

std::string known() {
  std::string s;
  for (const auto& n : methodNames()) s += (s.empty() ? "" : ", ") + n;
  return s;
}

std::optional<GradientWeighting> gradientOf(const std::string& name) {
  if (name.rfind("grad-", 0) != 0) return std::nullopt;
  return gradientWeightingFromString(name.substr(5));
}

}  // namespace

std::string checkMethodOptions(const std::string& name, const HomingOptions& o) {
  if (name == "hsv") return o.hsv.check();
  if (name == "rhsv") return o.rhsv.check();
  if (name == "argyros") return o.argyros.check();
  if (name == "goedeme-ransac") return o.goedeme_ransac.check();
  if (name == "goedeme-ekf") return o.goedeme_ekf.check();
  if (name == "alv") return o.alv.check();
  if (name == "predsearch") return o.predsearch.check();
  if (gradientOf(name)) return o.gradient.check();
  if (name == "rigid") return o.rigid.check();
  return "unknown homing method '" + name + "'; known: " + known();
}

std::string HomingOptions::check() const {
  std::string all;
  for (const auto& n :
       {"hsv", "rhsv", "argyros", "goedeme-ransac", "goedeme-ekf", "alv", "predsearch", "grad-aw", "rigid"}) {
    const std::string e = checkMethodOptions(n, *this);
    if (!e.empty()) all += (all.empty() ? "" : "; ") + std::string(n) + ": " + e;
  }
  return all;
}

std::unique_ptr<HomingMethod> makeMethod(const std::string& name, const HomingOptions& o) {
  if (const std::string e = checkMethodOptions(name, o); !e.empty())
    throw std::invalid_argument(e.rfind("unknown", 0) == 0 ? e : name + ": " + e);
  if (name == "hsv") return std::make_unique<HsvMethod>(o.hsv);
  if (name == "rhsv") return std::make_unique<RhsvMethod>(o.rhsv);
  if (name == "argyros") return std::make_unique<ArgyrosMethod>(o.argyros);
  if (name == "goedeme-ransac") return std::make_unique<GoedemeRansacMethod>(o.goedeme_ransac);
  if (name == "goedeme-ekf") return std::make_unique<GoedemeEkfMethod>(o.goedeme_ekf);
  if (name == "alv") return std::make_unique<AlvMethod>(o.alv);
  if (name == "predsearch") return std::make_unique<PredSearchMethod>(o.predsearch);
  if (const auto w = gradientOf(name)) {
    GradientOptions g = o.gradient;
    g.weighting = *w;
    return std::make_unique<GradientMethod>(g);
  }
  return std::make_unique<RigidMethod>(o.rigid);  // the only name left after the check
}

}  // namespace hl
