#pragma once
// How values are written on screen: degrees for angles (radians inside the code), fixed
// decimals with units, and "—" for anything absent or not finite.
//
//   hl::formatDegrees(snap.compass);     // "30.0°" or "—"
//   hl::formatMetres(1.234);             // "1.23 m"

#include <optional>

#include <QString>

namespace hl {

// Shown for every absent value.
QString absentText();

QString formatDegrees(std::optional<double> radians, int decimals = 1);
QString formatMetres(std::optional<double> metres, int decimals = 2);
QString formatSeconds(std::optional<double> seconds, int decimals = 3);

}  // namespace hl
