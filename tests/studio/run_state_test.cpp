// What the window shows about runs never lies: a run's results belong to
// the project they ran on (dropped when another project was opened
// meanwhile), a cancelled run leaves no old plan on the timeline as if it
// were current, and Space plays/pauses only where the timeline has focus,
// never typing into the editor that had it before.
#include <Qsci/qsciscintilla.h>

#include <QSignalSpy>
#include <QStandardPaths>
#include <QToolButton>
#include <QtTest>

#include "main_window.hpp"
#include "tasp/widgets/pddl_editor.hpp"
#include "tasp/widgets/plan_panels.hpp"
#include "tasp/widgets/plan_runner.hpp"
#include "tasp/widgets/timeline.hpp"

using tasp::studio::MainWindow;
using tasp::widgets::PlanRunner;

namespace {

const QString kProjects = TASP_PROJECTS;
const QString kSussman = kProjects + "/panda-sussman/project.yaml";
const QString kSpot = kProjects + "/spot-erase-board/project.yaml";

bool planAndWait(MainWindow& w) {
  QSignalSpy done(&w, &MainWindow::runFinished);
  if (!w.run()) return false;
  if (!done.wait(600000)) return false;
  return done.first().first().toBool();
}

}  // namespace

class RunStateTest : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName("tasp-test");
    QCoreApplication::setApplicationName("tasp-studio-run-state-test");
    QSettings().clear();
  }

  void aRunsResultsAreDroppedWhenAnotherProjectWasOpened() {
    MainWindow w;
    w.show();
    QVERIFY(w.openProject(kSussman));
    QSignalSpy finished(w.runner(), &PlanRunner::finished);
    QSignalSpy shown(&w, &MainWindow::runFinished);
    QVERIFY(w.run());
    QVERIFY(w.openProject(kSpot));  // while sussman plans
    QVERIFY(finished.wait(600000));
    QCoreApplication::processEvents();
    QVERIFY2(!w.refinementTree()->log(), "sussman's refinement log is shown in spot's window");
    QVERIFY(!w.timeline()->plan());
    QCOMPARE(shown.count(), 0);
    QVERIFY(w.projectPath().endsWith("spot-erase-board/project.yaml"));
  }

  void aCancelledRunLeavesNoOldPlanOnTheTimeline() {
    MainWindow w;
    w.show();
    QVERIFY(w.openProject(kSussman));
    QVERIFY(planAndWait(w));
    QVERIFY(w.timeline()->plan());
    QSignalSpy done(&w, &MainWindow::runFinished);
    QVERIFY(w.run());
    w.cancelRun();
    QVERIFY(done.wait(600000));
    QCOMPARE(w.runner()->last()->result->status, tasp::tamp::PlanStatus::Cancelled);
    QVERIFY2(!w.timeline()->plan(), "the previous run's plan is still on the timeline");
  }

  // The user types in the domain, clicks Play on the timeline, then presses
  // Space to pause: the editor gets no space, the playback pauses.
  void spaceAfterClickingThePlayButtonPausesAndTypesNothing() {
    MainWindow w;
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    // Xvfb has no window manager to activate the window: do it as one would.
    QApplication::setActiveWindow(&w);
    QTRY_VERIFY(w.isActiveWindow());
    QVERIFY(w.openProject(kSussman));
    QVERIFY(planAndWait(w));
    auto* editor = w.domainEditor();
    QVERIFY(editor);
    w.editorTabs()->setCurrentWidget(editor);
    editor->setFocus();
    QTRY_VERIFY(editor->hasFocus());
    const QString text = editor->text();
    QToolButton* play = nullptr;
    for (auto* b : w.timeline()->findChildren<QToolButton*>())
      if (b->toolTip().startsWith("Play")) play = b;
    QVERIFY(play);
    QTest::mouseClick(play, Qt::LeftButton);
    QVERIFY(w.timeline()->playing());
    QWidget* focus = QApplication::focusWidget();
    QVERIFY(focus);
    QTest::keyClick(focus, Qt::Key_Space);
    QCOMPARE(editor->text(), text);
    QVERIFY2(!w.timeline()->playing(), "Space did not pause");
  }
};

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  RunStateTest test;
  QTEST_SET_MAIN_SOURCE_PATH
  return QTest::qExec(&test, argc, argv);
}

#include "run_state_test.moc"
