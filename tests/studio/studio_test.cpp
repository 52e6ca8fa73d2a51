// The studio's window end to end, in a real X server (run-gui-test.sh):
// open every shipped project, plan on the worker thread, scrub, and check
// what the 3D view shows; live PDDL diagnostics in Problems; cancel; undo
// and redo; autosave recovery; the scripted screenshot mode.
#include <QDir>
#include <QDockWidget>
#include <QFile>
#include <QMenu>
#include <QPlainTextEdit>
#include <QProcess>
#include <QSet>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTreeWidget>
#include <QUndoStack>
#include <QtTest>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "image_compare.hpp"
#include "main_window.hpp"
#include "panel_table.hpp"
#include "tasp/skills/envelope_geometry.hpp"
#include "tasp/tamp/playback.hpp"
#include "tasp/widgets/pddl_editor.hpp"
#include "tasp/widgets/plan_panels.hpp"
#include "tasp/widgets/scene_view.hpp"
#include "tasp/widgets/timeline.hpp"

using tasp::studio::MainWindow;

namespace {

const QString kProjects = TASP_PROJECTS;
const QString kUnsavedNote = "\n; unsaved note\n";

using tasp::guitest::differingPixels;

// Red-dominant pixels (the highlight colour) within `r` pixels of `c`.
int redPixelsNear(const QImage& img, QPointF c, int r) {
  int n = 0;
  for (int y = static_cast<int>(c.y()) - r; y <= static_cast<int>(c.y()) + r; ++y)
    for (int x = static_cast<int>(c.x()) - r; x <= static_cast<int>(c.x()) + r; ++x) {
      if (x < 0 || y < 0 || x >= img.width() || y >= img.height()) continue;
      const QColor p = img.pixelColor(x, y);
      if (p.red() > 150 && p.red() > p.green() + 60 && p.red() > p.blue() + 60) ++n;
    }
  return n;
}

bool planAndWait(MainWindow& w) {
  QSignalSpy done(&w, &MainWindow::runFinished);
  if (!w.run()) return false;
  // Generous: the planner is in a worker thread and this machine is slow;
  // what is asserted is the outcome, not the time.
  if (!done.wait(600000)) return false;
  return done.first().first().toBool();
}

}  // namespace

class StudioTest : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);  // QSettings away from the user's
    QCoreApplication::setOrganizationName("tasp-test");
    QCoreApplication::setApplicationName("tasp-studio-test");
    QSettings().clear();
  }

  void everyShippedProjectOpensPlansAndPlaysBack_data() {
    QTest::addColumn<QString>("project");
    for (const char* p : {"spot-erase-board", "bimanual-peanut-butter", "panda-sussman",
                          "obstacle-first", "cupboard-fetch"})
      QTest::newRow(p) << kProjects + "/" + p + "/project.yaml";
  }
  void everyShippedProjectOpensPlansAndPlaysBack() {
    QFETCH(QString, project);
    MainWindow w;
    w.resize(1280, 800);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(w.openProject(project));
    QVERIFY2(w.loaded()->ok(), qPrintable(w.problemLines().join("\n")));
    for (const QString& line : w.problemLines())
      QVERIFY2(!line.contains(": error: "), qPrintable(line));
    QVERIFY(w.domainEditor() && w.problemEditor());
    QVERIFY(planAndWait(w));
    // The verifier's result is in Problems: the plan is valid.
    QStringList verified;
    for (const QString& line : w.problemLines())
      if (line.contains("tasp verify: ")) verified << line;
    QCOMPARE(verified.size(), 1);
    QVERIFY2(verified[0].startsWith("plan: note: tasp verify: the plan is valid ("),
             qPrintable(verified[0]));
    auto* tl = w.timeline();
    QVERIFY(tl->plan());
    QVERIFY(tl->plan()->duration > 0);
    QVERIFY(!tl->lanes().isEmpty());
    // Two times a quarter of the plan apart look different.
    tl->setTime(tl->plan()->duration * 0.25);
    const QImage a = w.sceneView()->grab();
    tl->setTime(tl->plan()->duration * 0.75);
    const QImage b = w.sceneView()->grab();
    QVERIFY(!a.isNull());
    QVERIFY2(differingPixels(a, b) > 200, "the 3D view did not change between two times");
    // The state inspector follows the timeline.
    tl->setAction(1);
    QCOMPARE(tl->currentAction(), 1);
    QVERIFY(!w.stateInspector()->section("unchanged").isEmpty() ||
            !w.stateInspector()->section("added").isEmpty());
    const QString name = QFileInfo(QFileInfo(project).path()).fileName();
    b.save(QString(TASP_ARTIFACTS) + "/studio-" + name + ".png");
  }

  // The robot is drawn where the plan says it is: highlighted, the red
  // pixels are around the projection of its base at that time.
  void spotIsDrawnWhereThePlanPutsIt() {
    MainWindow w;
    w.resize(1280, 800);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(w.openProject(kProjects + "/spot-erase-board/project.yaml"));
    QVERIFY(planAndWait(w));
    const auto plan = w.timeline()->plan();
    const int spot = *plan->scene->findRobot("spot");
    w.sceneView()->setHighlighted({"spot"});
    // Two places in the start room, which the default view sees into (in
    // the far room the walls hide it from this camera).
    const double t0 = plan->actions.front().start, t1 = plan->actions.front().end;
    const auto b0 = tasp::tamp::worldAt(*plan, t0)->basePose(spot).translation;
    const auto b1 = tasp::tamp::worldAt(*plan, t1)->basePose(spot).translation;
    QVERIFY(std::hypot(b1.x - b0.x, b1.y - b0.y) > 0.5);
    for (double f : {t0, t1}) {
      w.timeline()->setTime(f);
      const auto world = tasp::tamp::worldAt(*plan, f);
      QVERIFY(world);
      const auto pose = world->basePose(spot).translation;
      const auto at = w.sceneView()->project({pose.x, pose.y, pose.z});
      QVERIFY(at);
      const QImage img = w.sceneView()->grab();
      img.save(QString(TASP_ARTIFACTS) + QString("/studio-spot-highlight-%1.png").arg(f));
      const double dpr = img.devicePixelRatio();
      QVERIFY2(redPixelsNear(img, *at * dpr, 40) > 50,
               qPrintable(QString("no highlighted robot near (%1, %2) at %3 of the plan")
                              .arg(at->x())
                              .arg(at->y())
                              .arg(f)));
      // Elsewhere in the picture the robot is not.
      const auto away = w.sceneView()->project({pose.x + 3, pose.y + 3, pose.z});
      if (away) QVERIFY(redPixelsNear(img, *away * dpr, 20) < 10);
    }
  }

  // A failed refinement shows the colliding parts; the learned fact and the
  // PDDL action are in the details.
  void theDoorObstructionIsShownFromTheRefinementTree() {
    MainWindow w;
    w.resize(1280, 800);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(w.openProject(kProjects + "/spot-erase-board/project.yaml"));
    QVERIFY(planAndWait(w));
    QVERIFY(w.refinementTree()->selectFirstFailure());
    // The task plans are the loop's graph: the replan after learning
    // (blocks d1 b1) sits under the task plan it continues.
    QTreeWidget* tree = w.refinementTree();
    QCOMPARE(tree->topLevelItemCount(), 1);
    bool nested = false;
    for (int i = 0; i < tree->topLevelItem(0)->childCount(); ++i)
      nested = nested || tree->topLevelItem(0)->child(i)->text(0).startsWith("Task plan 2");
    QVERIFY(nested);
    const auto& hl = w.sceneView()->highlighted();
    QVERIFY(std::find(hl.begin(), hl.end(), "d1/panel") != hl.end());
    const QImage img = w.sceneView()->grab();
    img.save(QString(TASP_ARTIFACTS) + "/studio-spot-failure.png");

    // The trail of the first Pick is the hand's path: it goes somewhere.
    const auto plan = w.timeline()->plan();
    int pick = -1;
    for (std::size_t i = 0; i < plan->actions.size() && pick < 0; ++i)
      if (plan->actions[i].skill == "Pick") pick = static_cast<int>(i);
    QVERIFY(pick >= 0);
    const auto trail = w.trailOf(pick);
    QVERIFY(trail.size() > 2);
    double spread = 0;
    for (const auto& p : trail)
      spread = std::max(spread, std::hypot(p[0] - trail.front()[0], p[1] - trail.front()[1],
                                           p[2] - trail.front()[2]));
    QVERIFY(spread > 0.1);
    w.timeline()->setAction(pick);
    w.sceneView()->resetView();  // showing the failure framed the door
    const QImage before = w.sceneView()->grab();
    w.setTrailShown(true);
    QVERIFY(differingPixels(before, w.sceneView()->grab()) > 20);

    // Frames of a time range.
    QTemporaryDir frames;
    QString error;
    QCOMPARE(w.exportFrames(frames.path(), 1.0, 2.0, 5, true, {}, &error), 6);
    QCOMPARE(QDir(frames.path()).entryList({"frame_*.png"}).size(), 6);
    QCOMPARE(w.exportFrames(frames.path(), 1.0, 2.0, -1, true, {}, &error), -1);
    QVERIFY(error.contains("fps"));
  }

  void pddlErrorsAppearInProblemsAndJumpToSource() {
    MainWindow w;
    w.show();
    QVERIFY(w.openProject(kProjects + "/spot-erase-board/project.yaml"));
    auto* d = w.domainEditor();
    QVERIFY(d);
    const QString original = d->text();
    QVERIFY(!original.contains("frobnicated"));
    // An undefined predicate in goto's precondition.
    const int at = original.indexOf(":precondition (and");
    QVERIFY(at > 0);
    int line = 0, index = 0;
    d->lineIndexFromPosition(at + static_cast<int>(QString(":precondition (and").size()), &line,
                             &index);
    d->insertAt(" (frobnicated ?to)", line, index);  // one undo step, as typing is
    d->checkNow();
    const QStringList lines = w.problemLines();
    bool found = false;
    for (const QString& l : lines) found = found || l.contains("frobnicated");
    QVERIFY2(found, qPrintable(lines.join("\n")));
    QVERIFY(d->isModified());
    d->undo();
    d->checkNow();
    for (const QString& l : w.problemLines()) QVERIFY2(!l.contains("frobnicated"), qPrintable(l));
    // Nothing was written to the shipped project.
    QFile f(kProjects + "/spot-erase-board/domain.pddl");
    QVERIFY(f.open(QIODevice::ReadOnly));
    QVERIFY(!f.readAll().contains("frobnicated"));
  }

  // A project with errors opens anyway: its files in the editors, its
  // errors in Problems with where they are; Run refuses and says why.
  void aProjectWithErrorsOpensAndListsThem() {
    MainWindow w;
    w.show();
    const QString bad = QString(TASP_TEST_DATA) + "/projects/bad/wrong-arity.yaml";
    QVERIFY(w.openProject(bad));
    QVERIFY(!w.loaded()->ok());
    QVERIFY(w.editorFor(bad));
    QVERIFY(w.domainEditor());
    bool located = false;
    for (const QString& l : w.problemLines())
      located = located || (l.contains("wrong-arity.yaml:") && l.contains(": error: "));
    QVERIFY2(located, qPrintable(w.problemLines().join("\n")));
    QVERIFY(!w.run());
    QVERIFY(!w.runner()->running());
  }

  // A finished run keeps its inputs, seed and settings: re-running it gives
  // the same plan.
  void aFinishedRunCanBeRerunExactly() {
    MainWindow w;
    w.show();
    QVERIFY(w.openProject(kProjects + "/bimanual-peanut-butter/project.yaml"));
    QVERIFY(planAndWait(w));
    const auto first = *w.runner()->last();
    QVERIFY(first.result->plan);
    QVERIFY(!w.setSetting("seed", "99"));  // the form changes; the record does not
    QSignalSpy done(w.runner(), &tasp::widgets::PlanRunner::finished);
    QVERIFY(w.runner()->rerun(first.record));
    QVERIFY(done.wait(600000));
    const auto second = *w.runner()->last();
    QCOMPARE(second.record.settings.seed, first.record.settings.seed);
    QVERIFY(second.result->plan);
    QCOMPARE(tasp::tamp::refinedPlanJson(*second.result->plan),
             tasp::tamp::refinedPlanJson(*first.result->plan));
    QCOMPARE(second.record.number, first.record.number + 1);
  }

  void cancellingARunEndsItWithoutAPlan() {
    MainWindow w;
    w.show();
    QVERIFY(w.openProject(kProjects + "/spot-erase-board/project.yaml"));
    QSignalSpy done(&w, &MainWindow::runFinished);
    QSignalSpy progress(w.runner(), &tasp::widgets::PlanRunner::progressChanged);
    QVERIFY(w.run());
    QVERIFY(w.runner()->running());
    w.cancelRun();
    QVERIFY(done.wait(600000));
    QCOMPARE(done.first().first().toBool(), false);
    QVERIFY(!w.runner()->running());
    QVERIFY(w.runner()->last());
    QCOMPARE(w.runner()->last()->result->status, tasp::tamp::PlanStatus::Cancelled);
    QVERIFY(!progress.isEmpty());
  }

  void plannerSettingsAreUndoable() {
    MainWindow w;
    w.show();
    QVERIFY(w.openProject(kProjects + "/spot-erase-board/project.yaml"));
    const auto seed = w.settings().seed;
    QVERIFY(!w.setSetting("seed", std::to_string(seed + 5)));
    QCOMPARE(w.settings().seed, seed + 5);
    QVERIFY(w.setSetting("samples_per_action", "0"));  // refused, nothing pushed
    QCOMPARE(w.settingsUndo()->count(), 1);
    w.settingsUndo()->undo();
    QCOMPARE(w.settings().seed, seed);
    w.settingsUndo()->redo();
    QCOMPARE(w.settings().seed, seed + 5);
  }

  void panelsMenuTogglesEveryPanel() {
    MainWindow w;
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    const auto actions = w.panelsMenu()->actions();
    // One entry per row of the panel table, in its order, each its dock's.
    const auto& table = tasp::studio::panelTable();
    QCOMPARE(actions.size(), static_cast<int>(table.size()));
    for (std::size_t i = 0; i < table.size(); ++i) {
      auto* d = w.panelDock(table[i].id);
      QVERIFY2(d, table[i].id);
      QCOMPARE(actions[static_cast<int>(i)], d->toggleViewAction());
    }
    // The 3D view is a panel too: floated into its own window it still draws.
    QVERIFY(w.openProject(kProjects + "/panda-sussman/project.yaml"));
    auto* view = w.findChild<QDockWidget*>("dock.view");
    QVERIFY(view);
    const QImage docked = w.sceneView()->grab();
    view->setFloating(true);
    QVERIFY(QTest::qWaitForWindowExposed(view));
    const QImage floating = w.sceneView()->grab();
    QVERIFY(!floating.isNull());
    QSet<QRgb> colours;
    for (int y = 0; y < floating.height(); y += 4)
      for (int x = 0; x < floating.width(); x += 4) colours.insert(floating.pixel(x, y));
    docked.save(QString(TASP_ARTIFACTS) + "/studio-docked.png");
    floating.save(QString(TASP_ARTIFACTS) + "/studio-floating.png");
    QVERIFY2(colours.size() > 20, "the floated 3D view does not draw the scene");
    view->setFloating(false);
    QVERIFY(!docked.isNull());
    auto* problems = w.findChild<QDockWidget*>("dock.problems");
    QVERIFY(problems);
    for (QAction* a : actions)
      if (a->text() == problems->windowTitle()) {
        const bool before = problems->isVisible();
        a->trigger();
        QCOMPARE(problems->isVisible(), !before);
        a->trigger();
        QCOMPARE(problems->isVisible(), before);
      }
  }

  // Autosave and recovery: a studio killed with unsaved work leaves its
  // autosaved copy; the next one offers it back.
  void unsavedWorkIsRecoveredAfterACrash() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString src = QString(TASP_TEST_DATA) + "/projects/mini";
    for (const QString& f : QDir(src).entryList(QDir::Files))
      QVERIFY(QFile::copy(src + "/" + f, dir.filePath(f)));
    QDir().mkpath(dir.filePath("paths"));
    for (const QString& f : QDir(src + "/paths").entryList(QDir::Files))
      QFile::copy(src + "/paths/" + f, dir.filePath("paths/" + f));
    const QString project = dir.filePath("project.yaml");
    QFile original(dir.filePath("domain.pddl"));
    QVERIFY(original.open(QIODevice::ReadOnly));
    const QString edited = QString::fromUtf8(original.readAll()) + kUnsavedNote;
    original.close();
    // A studio in another process edits the domain, autosaves, and is
    // killed (SIGKILL: no closeEvent, no destructors, nothing flushed).
    QProcess child;
    child.start(QCoreApplication::applicationFilePath(), {"--crash-child", project});
    QVERIFY(child.waitForStarted());
    QByteArray said;
    while (!said.contains("autosaved") && child.state() == QProcess::Running &&
           child.waitForReadyRead(120000))
      said += child.readAllStandardOutput();
    QVERIFY2(said.contains("autosaved"), said.constData());
    child.kill();
    QVERIFY(child.waitForFinished(60000));
    QCOMPARE(child.exitStatus(), QProcess::CrashExit);
    qputenv("TASP_STUDIO_RECOVER", "yes");
    MainWindow w2;
    QVERIFY(w2.openProject(project));
    qunsetenv("TASP_STUDIO_RECOVER");
    QVERIFY(w2.domainEditor());
    QCOMPARE(w2.domainEditor()->text(), edited);
    QVERIFY(w2.domainEditor()->isModified());
    QFile f(dir.filePath("domain.pddl"));
    QVERIFY(f.open(QIODevice::ReadOnly));
    QVERIFY(!f.readAll().contains("unsaved note"));  // still only in the editor
  }

  void scriptedScreenshotWritesAPng() {
    QTemporaryDir dir;
    const QString out = dir.filePath("spot.png");
    QProcess p;
    p.start(TASP_STUDIO, {kProjects + "/spot-erase-board/project.yaml", "--plan", "--action", "7",
                          "--screenshot", out, "--size", "1280x800"});
    QVERIFY(p.waitForFinished(600000));
    QVERIFY2(p.exitCode() == 0, p.readAllStandardError().constData());
    QImage img(out);
    QCOMPARE(img.size(), QSize(1280, 800));
    img.save(QString(TASP_ARTIFACTS) + "/studio-spot-action7.png");
    // Bad input: a clear message and an exit code, no window left behind.
    QProcess bad;
    bad.start(TASP_STUDIO, {kProjects + "/spot-erase-board/project.yaml", "--screenshot", out,
                            "--size", "12x12"});
    QVERIFY(bad.waitForFinished(60000));
    QCOMPARE(bad.exitCode(), 31);
    QVERIFY(bad.readAllStandardError().contains("--size"));
  }
};

// `studio_test --crash-child PROJECT`: the process the recovery test kills.
// It opens the project, makes an unsaved edit, autosaves, says so, and waits.
int crashChild(int argc, char** argv) {
  QApplication app(argc, argv);
  QStandardPaths::setTestModeEnabled(true);
  MainWindow w;
  w.show();
  if (!w.openProject(QString::fromLocal8Bit(argv[2])) || !w.domainEditor()) return 2;
  w.domainEditor()->append(kUnsavedNote);
  w.autosave();
  std::printf("autosaved\n");
  std::fflush(stdout);
  return QApplication::exec();
}

int main(int argc, char** argv) {
  if (argc == 3 && std::strcmp(argv[1], "--crash-child") == 0) return crashChild(argc, argv);
  QApplication app(argc, argv);
  app.setAttribute(Qt::AA_Use96Dpi, true);
  StudioTest test;
  QTEST_SET_MAIN_SOURCE_PATH
  return QTest::qExec(&test, argc, argv);
}

#include "studio_test.moc"
