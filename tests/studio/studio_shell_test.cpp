// The window's structure and the authoring that starts a project: the
// panels built from one table and View > Reset Layout, the Problems panel
// (message first, where relative to the project), status messages that can
// be seen, the welcome page and New Project.
#include <QDir>
#include <QDockWidget>
#include <QFileInfo>
#include <QHeaderView>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTimer>
#include <QTreeWidget>
#include <QtTest>

#include "main_window.hpp"
#include "panel_table.hpp"
#include "tasp/widgets/acm_job.hpp"
#include "tasp/widgets/robot_project_dialog.hpp"
#include "tasp/widgets/timeline.hpp"
#include "welcome_page.hpp"

using tasp::studio::MainWindow;

namespace {

const QString kProjects = TASP_PROJECTS;
const QString kTestData = TASP_TEST_DATA;

bool planAndWait(MainWindow& w) {
  QSignalSpy done(&w, &MainWindow::runFinished);
  if (!w.run()) return false;
  // Generous: the planner is in a worker thread and this machine is slow;
  // what is asserted is the outcome, not the time.
  if (!done.wait(600000)) return false;
  return done.first().first().toBool();
}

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

  // No project open: the welcome page is in front, listing every shipped
  // example (a folder of projects/ with a project.yaml) with its picture;
  // a click on one opens it and brings the 3D view forward.
  void welcomePageOpensAnExample() {
    MainWindow w(MainWindow::Mode::Scripted);
    w.resize(1400, 900);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(w.welcomePage());
    QVERIFY(!w.panelDock("welcome")->visibleRegion().isEmpty());
    QVERIFY(w.panelDock("view")->visibleRegion().isEmpty());
    QCOMPARE(QFileInfo(w.examplesFolder()).canonicalFilePath(),
             QFileInfo(kProjects).canonicalFilePath());
    QStringList shipped;
    const QDir projects(kProjects);
    for (const QString& d : projects.entryList(QDir::Dirs | QDir::NoDotAndDotDot, QDir::Name))
      if (QFileInfo::exists(projects.filePath(d + "/project.yaml"))) shipped << d;
    QListWidget* examples = w.welcomePage()->examples();
    QStringList listed;
    for (int i = 0; i < examples->count(); ++i) {
      listed << examples->item(i)->text();
      QVERIFY2(!examples->item(i)->icon().pixmap(examples->iconSize()).isNull(),
               qPrintable(examples->item(i)->text()));
    }
    QCOMPARE(listed, shipped);
    w.grab().save(QString(TASP_ARTIFACTS) + "/studio-welcome.png");
    const int row = static_cast<int>(shipped.indexOf("panda-sussman"));
    QVERIFY(row >= 0);
    QListWidgetItem* item = examples->item(row);
    examples->scrollToItem(item);
    QTest::mouseClick(examples->viewport(), Qt::LeftButton, {},
                      examples->visualItemRect(item).center());
    QCOMPARE(QFileInfo(w.projectPath()).canonicalFilePath(),
             QFileInfo(kProjects + "/panda-sussman/project.yaml").canonicalFilePath());
    QVERIFY(w.loaded() && w.loaded()->ok());
    QVERIFY(!w.panelDock("view")->visibleRegion().isEmpty());
    // A recent project opens the same way.
    const QString recent = kProjects + "/ros-panda-pick/project.yaml";
    w.welcomePage()->setRecent({recent});
    QListWidget* recentList = w.welcomePage()->recent();
    QTest::mouseClick(recentList->viewport(), Qt::LeftButton, {},
                      recentList->visualItemRect(recentList->item(0)).center());
    QCOMPARE(QFileInfo(w.projectPath()).canonicalFilePath(), QFileInfo(recent).canonicalFilePath());
  }

  // The dark theme is the palette of resources/themes/dark.json.
  void theDarkThemeComesFromTheResources() {
    QFile f(":/themes/dark.json");
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QJsonObject roles = QJsonDocument::fromJson(f.readAll()).object();
    QVERIFY(roles.contains("Window") && roles.contains("Text"));
    MainWindow w(MainWindow::Mode::Scripted);
    w.setDarkTheme(true);
    QCOMPARE(QApplication::palette().color(QPalette::Window), QColor(roles["Window"].toString()));
    QCOMPARE(QApplication::palette().color(QPalette::Text), QColor(roles["Text"].toString()));
    w.setDarkTheme(false);
    QCOMPARE(QApplication::palette().color(QPalette::Window),
             QApplication::style()->standardPalette().color(QPalette::Window));
  }

  // File > New Project, as a user makes one: the dialog opens on the Panda
  // shipped in projects/models, already loaded; a folder, Create; the
  // project opens with no errors in Problems and F5 solves it.
  void newProjectLoadsAndPlans() {
    QTemporaryDir out;
    const QString folder = out.path() + "/first-project";
    MainWindow w(MainWindow::Mode::Scripted);
    w.resize(1200, 800);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    bool driven = false;
    QString status;
    // Runs inside the dialog's event loop; a failure rejects the dialog so
    // the test ends instead of waiting on it.
    QTimer::singleShot(0, [&] {
      auto* dialog =
          qobject_cast<tasp::widgets::RobotProjectDialog*>(QApplication::activeModalWidget());
      if (!dialog) {
        status = "no New Project dialog";
        return;
      }
      auto fail = [&](const QString& why) {
        status = why + ": " + dialog->status();
        dialog->reject();
      };
      const auto* robot = dialog->robot().robot();
      if (!robot) return fail("the shipped robot is not loaded");
      if (!QFileInfo(dialog->sourceForm()->source().urdf)
               .canonicalFilePath()
               .startsWith(QFileInfo(kProjects + "/models").canonicalFilePath()))
        return fail("the robot is not the shipped one: " + dialog->sourceForm()->source().urdf);
      // Fewer samples for the matrix than a user's default: this is about
      // the project, not the matrix.
      dialog->setAcmSamples(200);
      dialog->findChild<QPushButton*>("loadRobot")->click();
      auto* create = dialog->findChild<QPushButton*>("createProject");
      if (!QTest::qWaitFor([&] { return !dialog->acmJob()->running() && create->isEnabled(); },
                           600000))
        return fail("the matrix did not finish");
      dialog->setFolder(folder);
      create->click();
      status = dialog->status();
      driven = dialog->result() == QDialog::Accepted;
      if (!driven) dialog->reject();
    });
    auto* action = w.findChild<QAction*>("newProject");
    QVERIFY(action);
    action->trigger();
    QVERIFY2(driven, qPrintable(status));
    QCOMPARE(QFileInfo(w.projectPath()).canonicalFilePath(),
             QFileInfo(folder + "/project.yaml").canonicalFilePath());
    QVERIFY2(w.loaded() && w.loaded()->ok(), qPrintable(w.problemLines().join("\n")));
    for (const QString& line : w.problemLines())
      QVERIFY2(!line.contains(": error: "), qPrintable(line));
    QVERIFY(planAndWait(w));
    QVERIFY(w.timeline()->plan());
    QVERIFY(!w.timeline()->plan()->actions.empty());
  }
};

QTEST_MAIN(StudioShellTest)
#include "studio_shell_test.moc"
