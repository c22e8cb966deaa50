#include "widgets/view_export.h"

#include <QBuffer>
#include <QFileInfo>
#include <QImage>
#include <QPageSize>
#include <QPdfWriter>
#include <QSaveFile>
#include <QSvgGenerator>

namespace hl {

namespace {

bool fail(QString* error, const QString& path, const QString& problem) {
  if (error) *error = QStringLiteral("%1: %2").arg(path, problem);
  return false;
}

// The formats render into memory first, so that a painting problem never leaves a partial
// file and the file is only opened once there is something to write.
QByteArray renderPng(QSize size, const PaintFunction& paint) {
  QImage image(size, QImage::Format_ARGB32_Premultiplied);
  image.fill(Qt::white);
  {
    QPainter p(&image);
    p.setRenderHint(QPainter::Antialiasing);
    paint(p, QRectF(QPointF(0, 0), QSizeF(size)));
  }
  QByteArray bytes;
  QBuffer buffer(&bytes);
  buffer.open(QIODevice::WriteOnly);
  if (!image.save(&buffer, "PNG")) return {};
  return bytes;
}

QByteArray renderSvg(QSize size, const PaintFunction& paint, const QString& title) {
  QByteArray bytes;
  QBuffer buffer(&bytes);
  buffer.open(QIODevice::WriteOnly);
  QSvgGenerator svg;
  svg.setOutputDevice(&buffer);
  svg.setSize(size);
  svg.setViewBox(QRect(QPoint(0, 0), size));
  svg.setTitle(title);
  svg.setDescription(QStringLiteral("HomingLab"));
  {
    QPainter p(&svg);
    p.setRenderHint(QPainter::Antialiasing);
    paint(p, QRectF(QPointF(0, 0), QSizeF(size)));
  }
  return bytes;
}

QByteArray renderPdf(QSize size, const PaintFunction& paint, const QString& title) {
  QByteArray bytes;
  QBuffer buffer(&bytes);
  buffer.open(QIODevice::WriteOnly);
  QPdfWriter pdf(&buffer);
  pdf.setTitle(title);
  pdf.setCreator(QStringLiteral("HomingLab"));
  // One PDF point per pixel: the page is exactly the painting, no margins.
  pdf.setResolution(72);
  pdf.setPageSize(QPageSize(QSizeF(size), QPageSize::Point, QString(), QPageSize::ExactMatch));
  pdf.setPageMargins(QMarginsF(0, 0, 0, 0));
  {
    QPainter p(&pdf);
    p.setRenderHint(QPainter::Antialiasing);
    // The paint rectangle may differ from `size` by rounding of the page; fit into it.
    const QRect page = p.viewport();
    p.fillRect(page, Qt::white);
    paint(p, QRectF(page));
  }
  return bytes;
}

}  // namespace

bool exportPainting(const QString& path, QSize size, const PaintFunction& paint, QString* error) {
  const QString suffix = QFileInfo(path).suffix().toLower();
  if (suffix != "png" && suffix != "svg" && suffix != "pdf")
    return fail(error, path, QStringLiteral("unknown export format '%1' (use .png, .svg or .pdf)").arg(suffix));
  if (size.isEmpty()) return fail(error, path, QStringLiteral("empty size %1x%2").arg(size.width()).arg(size.height()));
  if (!paint) return fail(error, path, QStringLiteral("nothing to paint"));

  const QString title = QFileInfo(path).completeBaseName();
  const QByteArray bytes = suffix == "png"   ? renderPng(size, paint)
                           : suffix == "svg" ? renderSvg(size, paint, title)
                                             : renderPdf(size, paint, title);
  if (bytes.isEmpty()) return fail(error, path, QStringLiteral("could not encode the %1").arg(suffix.toUpper()));

  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly)) return fail(error, path, file.errorString());
  if (file.write(bytes) != bytes.size()) {
    const QString why = file.errorString();
    file.cancelWriting();
    return fail(error, path, why);
  }
  if (!file.commit()) return fail(error, path, file.errorString());
  return true;
}

QString exportFileFilter() { return QStringLiteral("PNG image (*.png);;SVG drawing (*.svg);;PDF document (*.pdf)"); }

}  // namespace hl
