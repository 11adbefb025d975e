#include "ui/main_window/dock_action.hpp"

#include <QAction>
#include <QDockWidget>

namespace vizir::ui {

void showAndRaise(QDockWidget* dock) {
  dock->show();
  dock->raise();
  if (QWidget* w = dock->widget()) w->setFocus(Qt::ShortcutFocusReason);
}

QAction* showDockAction(QDockWidget* dock, const QKeySequence& shortcut) {
  auto* a = new QAction(dock->windowTitle(), dock);
  a->setObjectName(dock->objectName() + QStringLiteral("Action"));
  a->setCheckable(true);
  a->setChecked(!dock->isHidden());
  a->setShortcut(shortcut);
  a->setStatusTip(QObject::tr("Show the %1 dock (closes it when it is in view)").arg(dock->windowTitle()));
  // isHidden(): closed by the user; isVisible() false but not hidden: behind another tab.
  QObject::connect(dock, &QDockWidget::visibilityChanged, a, [a, dock] { a->setChecked(!dock->isHidden()); });
  QObject::connect(a, &QAction::triggered, dock, [a, dock] {
    if (dock->isVisible() && !dock->visibleRegion().isEmpty())
      dock->close();
    else
      showAndRaise(dock);
    a->setChecked(!dock->isHidden());
  });
  return a;
}

}  // namespace vizir::ui
