#pragma once
// The map's legend: a column at the right of the map that names every symbol the scene
// draws, grouped by layer, with a check box per layer (pair vectors, field, playback) that
// shows or hides it; the field's error colour bar and the scale bar are in it too. The data
// are fitted and clipped to the rest (mapLayout), so the legend hides nothing and nothing
// runs over it. Screen and exports draw the same legend (paintMap).
//
//   const hl::MapLayout l = hl::mapLayout(scene, rect);
//   hl::drawMapLegend(painter, scene, l.legend, transform.scale);
//   if (auto layer = hl::mapLegendToggleAt(scene, l.legend, click, fontMetrics())) toggle(*layer);

#include <optional>
#include <vector>

#include <QFontMetricsF>
#include <QPainter>
#include <QRectF>
#include <QString>

namespace hl {

struct MapScene;

enum class MapLayer { Vectors, Field, Run };

struct MapLayout {
  QRectF data;    // where the map is fitted and drawn
  QRectF legend;  // empty when the scene has nothing to explain or the target is too narrow
};
MapLayout mapLayout(const MapScene& scene, const QRectF& target);

bool mapLayerShown(const MapScene& scene, MapLayer layer);
// The labels the legend lists, top to bottom (layer headers included), for tests and tooltips.
std::vector<QString> mapLegendLabels(const MapScene& scene);
// `scale`: px per m of the map, for the scale bar.
void drawMapLegend(QPainter& p, const MapScene& scene, const QRectF& legend, double scale);
// The layer whose check box row is at `pos`, if any.
std::optional<MapLayer> mapLegendToggleAt(const MapScene& scene, const QRectF& legend, const QPointF& pos,
                                          const QFontMetricsF& fm);

}  // namespace hl
