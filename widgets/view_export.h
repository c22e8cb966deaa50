#pragma once
// Saving what a view paints as a file, the same code for every view: PNG (raster), SVG and
// PDF (vector). The painting function draws into any QPainter and target rectangle, so the
// widget's paintEvent and the export share one drawing.
//
//   QString error;
//   if (!hl::exportPainting(path, {800, 600}, [&](QPainter& p, const QRectF& r) { paintMap(p, scene, r); },
//                           &error))
//     QMessageBox::warning(this, tr("Export"), error);
//   QFileDialog::getSaveFileName(this, tr("Export"), {}, hl::exportFileFilter());

#include <functional>

#include <QPainter>
#include <QRectF>
#include <QSize>
#include <QString>

namespace hl {

using PaintFunction = std::function<void(QPainter& painter, const QRectF& target)>;

// Writes what `paint` draws into `path`, format by suffix (case-insensitive): .png (raster,
// `size` pixels, white background), .svg (QSvgGenerator, vector), .pdf (QPdfWriter, vector,
// page fitted to size). Written atomically (QSaveFile): a failed export leaves an existing
// file untouched. False, with *error (may be null) naming the file and the problem, for an
// unknown suffix, an empty size or a write failure.
bool exportPainting(const QString& path, QSize size, const PaintFunction& paint, QString* error);

// "PNG image (*.png);;SVG drawing (*.svg);;PDF document (*.pdf)" for QFileDialog.
QString exportFileFilter();

}  // namespace hl
