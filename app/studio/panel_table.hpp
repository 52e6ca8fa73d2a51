#pragma once
// The studio's dock panels as one table: each row names a panel (its id,
// the title in its dock and in the Panels menu, where it goes in the default
// layout) and the MainWindow member that makes its widget. MainWindow builds
// the docks, the Panels menu and View > Reset Layout from the table alone, so
// adding a panel is one row here (panels.cpp) and the panel's own class.
#include <QSize>
#include <QString>
#include <Qt>
#include <vector>

class QWidget;

namespace tasp::studio {

class MainWindow;

struct PanelSpec {
  // Where the panel goes in the default layout, beside a panel of an
  // earlier row (`beside`): alone in its area, in the same tab group, or
  // split to its right.
  enum class Placement { Alone, TabbedWith, RightOf };

  const char* id;     // the dock's object name is "dock.<id>" (saveState keys on it)
  const char* title;  // translated with MainWindow's context
  Qt::DockWidgetArea area;
  Placement placement = Placement::Alone;
  const char* beside = nullptr;  // the id of an earlier row, for TabbedWith/RightOf
  bool raised = false;           // the visible tab of its group by default
  // The default size: the width among the panels side by side, the height
  // among the rows of its area; 0 leaves it to Qt.
  QSize size;
  // Makes the panel's widget (a MainWindow member: the panels talk to the
  // window's documents and to each other through it).
  QWidget* (MainWindow::*make)();
};

// The table, in Panels-menu order.
const std::vector<PanelSpec>& panelTable();

[[nodiscard]] inline QString dockName(const char* id) { return QString("dock.") + id; }

}  // namespace tasp::studio
