// The window's structure and the authoring that starts a project: the
// panels built from one table and View > Reset Layout, the Problems panel
// (message first, where relative to the project), status messages that can
// be seen, the welcome page and New Project.
#include <QDockWidget>
#include <QFileInfo>
#include <QHeaderView>
#include <QLabel>
#include <QStatusBar>
#include <QTreeWidget>
#include <QtTest>

#include "main_window.hpp"
#include "panel_table.hpp"

using tasp::studio::MainWindow;

namespace {

const QString kProjects = TASP_PROJECTS;
const QString kTestData = TASP_TEST_DATA;

}  // namespace

class StudioShellTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  // View > Reset Layout: a closed panel, a floated one and one moved to
  // another area are all back where the table puts them.
  void resetLayoutRestoresTheTablesLayout() {
    MainWindow w(MainWindow::Mode::Scripted);
    w.resize(1400, 900);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QDockWidget* problems = w.panelDock("problems");
    QDockWidget* log = w.panelDock("log");
    QDockWidget* scene = w.panelDock("scene");
    QVERIFY(problems && log && scene);
    problems->close();
    log->setFloating(true);
    w.addDockWidget(Qt::RightDockWidgetArea, scene);
    QVERIFY(!problems->isVisible());
    QCOMPARE(w.dockWidgetArea(scene), Qt::RightDockWidgetArea);
    auto* reset = w.findChild<QAction*>("resetLayout");
    QVERIFY(reset);
    reset->trigger();
    QApplication::processEvents();
    for (const auto& p : tasp::studio::panelTable()) {
      QDockWidget* d = w.panelDock(p.id);
      QVERIFY2(!d->isHidden() && !d->isFloating(), p.id);
      QCOMPARE(w.dockWidgetArea(d), p.area);
      if (p.placement == tasp::studio::PanelSpec::Placement::TabbedWith)
        QVERIFY2(w.tabifiedDockWidgets(w.panelDock(p.beside)).contains(d), p.id);
    }
    // Raised rows are the visible tab of their group.
    QVERIFY(!w.panelDock("refinement")->visibleRegion().isEmpty());
    QVERIFY(w.panelDock("problems")->visibleRegion().isEmpty());
  }

  // A project with errors: each row reads the message first, then where,
  // relative to the project's folder (no absolute path before the message).
  void problemsShowTheMessageFirstAndWhereRelative() {
    MainWindow w(MainWindow::Mode::Scripted);
    w.show();
    const QString bad = kTestData + "/projects/bad/wrong-arity.yaml";
    QVERIFY(w.openProject(bad));
    QTreeWidget* problems = w.problemsPanel();
    QVERIFY(problems->topLevelItemCount() > 0);
    QCOMPARE(problems->headerItem()->text(0), QString("Message"));
    const QString folder = QFileInfo(bad).absolutePath();
    bool located = false;
    for (int i = 0; i < problems->topLevelItemCount(); ++i) {
      const auto* row = problems->topLevelItem(i);
      const QString where = row->text(1);
      QVERIFY2(!where.contains(folder), qPrintable(where));
      QVERIFY2(!row->text(0).isEmpty() && !row->text(0).startsWith('/'), qPrintable(row->text(0)));
      located = located || where.startsWith("wrong-arity.yaml:");
    }
    QVERIFY2(located, qPrintable(w.problemLines().join("\n")));
    // The one-line form keeps "where: severity: message", where as shown.
    bool lineForm = false;
    for (const QString& l : w.problemLines())
      lineForm = lineForm || (l.startsWith("wrong-arity.yaml:") && l.contains(": error: "));
    QVERIFY2(lineForm, qPrintable(w.problemLines().join("\n")));
  }

  // A status message has room left of the run's permanent label: the label
  // does not take the bar's width.
  void statusMessagesAreVisible() {
    MainWindow w(MainWindow::Mode::Scripted);
    w.resize(1200, 800);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    const QString message = "Picked the_table_in_the_middle_of_the_room";
    w.statusBar()->showMessage(message);
    QApplication::processEvents();
    QLabel* runLabel = nullptr;
    for (auto* l : w.statusBar()->findChildren<QLabel*>())
      if (l->text() == w.runStatus()) runLabel = l;
    QVERIFY(runLabel);
    const int room = runLabel->geometry().left();
    const int needed = w.statusBar()->fontMetrics().horizontalAdvance(message);
    QVERIFY2(room > needed,
             qPrintable(QString("%1 px left of the label, %2 needed").arg(room).arg(needed)));
  }
};

QTEST_MAIN(StudioShellTest)
#include "studio_shell_test.moc"
