#include "help_dialog.h"

#include <QDialogButtonBox>
#include <QTextBrowser>
#include <QVBoxLayout>

#include "dataset/import_registry.h"

namespace hl::gui {

const std::vector<MethodReference>& methodReferences() {
  static const std::vector<MethodReference> refs{
      {"hsv", "seed 000, section 3.1, Algorithm 1",
       "Homing from stereo vision: SIFT matches with depth on 5-image strips; rotation and translation from the "
       "matched 3D points"},
      {"rhsv", "seed 000, sections 3.2-3.3, Algorithm 2",
       "Robust HSV: IMU tilt compensation (eq. 6), near-feature filter (eq. 8), sonar histogram obstacle avoidance "
       "(eq. 10)"},
      {"argyros", "seed 001, section III (after Argyros et al.)",
       "Structureless omnidirectional homing from bearing differences of matched features"},
      {"goedeme-ransac", "seed 001, section IV (RANSAC)",
       "Structure-based homing: local 3D map of the matches by triangulation, RANSAC for the robot pose"},
      {"goedeme-ekf", "seed 001, section IV (EKF, eq. 5)",
       "Goal estimation with an EKF over KLT-tracked bearings while driving"},
      {"alv", "seed 002 (Online-ALV)", "Average landmark vector from compass-aligned bearings"},
      {"predsearch", "seed 002 (PredSearchEDA)",
       "Searches the movement whose predicted bearings best match the home's"},
      {"grad-aw", "seed 002 (gradient, angle weighting)", "Gradient of the bearing-difference error, angle-weighted"},
      {"grad-nw", "seed 002 (gradient, no weighting)", "Gradient of the bearing-difference error, unweighted"},
      {"grad-kw", "seed 002 (gradient, kernel weighting)", "Gradient of the bearing-difference error, kernel-weighted"},
      {"rigid", "HomingLab baseline, not from the papers (ALGORITHMS.md section 6)",
       "Rigid 3D registration of the matched points (RANSAC + least squares): metric vector and heading"},
  };
  return refs;
}

QString helpHtml() {
  QString html = QStringLiteral(
      "<h2>Dataset formats</h2><p>File &gt; Open Dataset reads a folder in place; the "
      "first format whose layout matches is used.</p><table cellpadding='3'>");
  for (const Importer& imp : importers())
    html += QString("<tr><td><b>%1</b></td><td>%2</td></tr>")
                .arg(QString::fromUtf8(imp.name).toHtmlEscaped(), QString::fromUtf8(imp.summary).toHtmlEscaped());
  html += QStringLiteral(
      "</table><p>The native format is described in datasets/README.md; FORMATS.md lists every layout.</p>"
      "<h2>Homing methods</h2><p>Seed 000: homing with stereo vision (HSV, RHSV). Seed 001: Goedem&eacute; et al., "
      "omnidirectional homing. Seed 002: bearing-only homing (Online-ALV, PredSearchEDA, gradients).</p>"
      "<table cellpadding='3'>");
  for (const MethodReference& m : methodReferences())
    html += QString("<tr><td><b>%1</b></td><td>%2</td><td>%3</td></tr>")
                .arg(QString::fromUtf8(m.name), QString::fromUtf8(m.paper).toHtmlEscaped(),
                     QString::fromUtf8(m.summary).toHtmlEscaped());
  html += QStringLiteral(
      "</table><h2>Using the workbench</h2><p>Pick the home (Shift+click on the map, or Use as home) and the current "
      "snapshot (click); the matches appear in the centre, coloured by what the method in the results table did with "
      "them. Run &gt; Compute Vector Field draws the selected method's field for the home; Run &gt; Playback runs a "
      "closed-loop homing.</p>");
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
