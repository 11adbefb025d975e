// The View menu's entry for a dock, in place of QDockWidget::toggleViewAction(), which hides a
// dock that is open but covered by another tab of its group: this one shows and raises a closed
// or covered dock (and gives it the focus), and closes only a dock that is in view. Checked
// while the dock is open.
#pragma once

#include <QKeySequence>

class QAction;
class QDockWidget;

namespace vizir::ui {

QAction* showDockAction(QDockWidget* dock, const QKeySequence& shortcut = {});
/// Shows `dock`, brings its tab to the front and focuses its content.
void showAndRaise(QDockWidget* dock);

}  // namespace vizir::ui
