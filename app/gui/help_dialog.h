#pragma once
// Help > Formats and Methods: every dataset format the loader reads and every homing method
// with the paper (and section) it comes from.
//
//   (new hl::gui::HelpDialog(window))->show();

#include <vector>

#include <QDialog>
#include <QString>

namespace hl::gui {

struct MethodReference {
  const char* name;     // registry name
  const char* paper;    // seed paper and section
  const char* summary;  // one line
};
// One entry per registered method (a test checks it against methodNames()).
const std::vector<MethodReference>& methodReferences();
// The dialog's text (HTML): formats (from the importer table) and methods.
QString helpHtml();

class HelpDialog : public QDialog {
  Q_OBJECT

 public:
  explicit HelpDialog(QWidget* parent = nullptr);
};

}  // namespace hl::gui
