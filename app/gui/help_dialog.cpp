#include "help_dialog.h"

#include <QDialogButtonBox>
#include <QTextBrowser>
#include <QVBoxLayout>

#include "dataset/import_registry.h"
#include "homing/registry.h"

namespace hl::gui {

QString helpHtml() {
  QString html = QStringLiteral(
      "<h2>Dataset formats</h2><p>File &gt; Open Dataset reads a folder in place; the "
      "first format whose layout matches is used.</p><table cellpadding='3'>");
  for (const Importer& imp : importers())
    html += QString("<tr><td><b>%1</b></td><td>%2</td></tr>")
                .arg(QString::fromUtf8(imp.name).toHtmlEscaped(), QString::fromUtf8(imp.summary).toHtmlEscaped());
  html += QStringLiteral(
      "</table><p>The native format is described in datasets/README.md; docs/formats.md lists every layout.</p>"
      "<h2>Homing methods</h2><p>Fang &amp; Lyons 2018: homing with stereo vision (HSV, RHSV). "
      "Goedem&eacute; et al. 2005: omnidirectional homing. Schroeter &amp; Newman 2008: bearing-only homing "
      "(Online-ALV, PredSearchEDA, gradients). Full citations: docs/PAPERS.md.</p>"
      "<table cellpadding='3'>");
  for (const MethodInfo& m : methodTable())
    html += QString("<tr><td><b>%1</b></td><td>%2</td><td>%3</td></tr>")
                .arg(QString::fromStdString(m.name), QString::fromStdString(m.citation).toHtmlEscaped(),
                     QString::fromStdString(m.summary).toHtmlEscaped());
  html += QStringLiteral(
      "</table><h2>Using the workbench</h2><p>Pick the home (Shift+click on the map, or Use as home) and the current "
      "snapshot (click); the matches appear in the centre, coloured by what the method in the results table did with "
      "them. Run &gt; Compute Vector Field draws the selected method's field for the home; Run &gt; Playback runs a "
      "playback.</p>");
  return html;
}

HelpDialog::HelpDialog(QWidget* parent) : QDialog(parent) {
  setWindowTitle(tr("HomingLab — Formats and Methods"));
  auto* text = new QTextBrowser;
  text->setHtml(helpHtml());
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(text);
  layout->addWidget(buttons);
  resize(820, 640);
}

}  // namespace hl::gui
