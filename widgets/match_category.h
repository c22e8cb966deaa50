#pragma once
// How the correspondence view draws one match: the category its method flags put it in,
// with a name and a colour readable on photos, and the text describing one feature.
//
//   hl::MatchCategory c = hl::matchCategory(vector.flags[k]);
//   pen.setColor(hl::categoryColour(c));  legend->setText(hl::categoryName(c));
//   label->setText(hl::describeObservation(pair.correspondences[k].home));

#include <optional>

#include <QColor>
#include <QString>

#include "homing/correspondence.h"
#include "homing/homing_vector.h"

namespace hl {

// How one correspondence is drawn. Precedence when several flags are set: Outlier,
// FilteredNear, NoDepth, Used; no flag = Kept (kept by the matcher, not used by the method,
// or no method chosen).
enum class MatchCategory { Used, Outlier, FilteredNear, NoDepth, Kept };
inline constexpr int kMatchCategoryCount = 5;

MatchCategory matchCategory(const MatchFlags& flags);
// The category of index 0..kMatchCategoryCount-1 (the enum's order).
MatchCategory categoryAt(int index);
QString categoryName(MatchCategory c);   // "used", "outlier", "filtered (near)", "no depth", "kept"
QColor categoryColour(MatchCategory c);  // green, red, orange, grey-blue, yellow

// "u 412.0, v 88.5 · bearing 10.5° · elevation -3.0° · depth 1.23 m · point (3.10, 0.40, 1.20) m".
// Parts the observation lacks (or that are not finite) are left out; depth is not part of an
// observation, so it is shown only when given (e.g. View::depthAt of the pixel).
QString describeObservation(const FeatureObservation& o, std::optional<double> depth = std::nullopt);

}  // namespace hl
