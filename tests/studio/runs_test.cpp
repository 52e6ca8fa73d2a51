// Runs in the studio: Export Frames keeps the window alive and can be
// cancelled without leaving a broken frame.
#include <QDir>
#include <QImage>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>
#include <cmath>

#include <Qsci/qsciscintilla.h>

#include <QChart>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QLineEdit>
#include <QLineSeries>
#include <QMenuBar>
#include <QTableWidget>
#include <QTreeWidget>

#include "frame_exporter.hpp"
#include "main_window.hpp"
#include "tasp/tamp/playback.hpp"
#include "tasp/tamp/tamp.hpp"
#include "tasp/widgets/find_replace_bar.hpp"
#include "tasp/widgets/joint_plot.hpp"
#include "tasp/widgets/pddl_editor.hpp"
#include "tasp/widgets/plan_runner.hpp"
#include "tasp/widgets/run_history.hpp"
#include "tasp/widgets/scene_panel.hpp"
#include "tasp/widgets/scene_view.hpp"
#include "tasp/widgets/timeline.hpp"

using tasp::studio::FrameExporter;
using tasp::studio::MainWindow;

namespace {

const QString kProjects = TASP_PROJECTS;
const QString kSussman = kProjects + "/panda-sussman/project.yaml";

bool planAndWait(MainWindow& w) {
  QSignalSpy done(&w, &MainWindow::runFinished);
  if (!w.run()) return false;
  if (!done.wait(600000)) return false;
  return done.first().first().toBool();
}

// A copy of panda-sussman (seed 1 in its file) the test may edit and save.
bool copySussman(const QString& to) {
  const QString from = kProjects + "/panda-sussman";
  for (const QString& f : QDir(from).entryList(QDir::Files))
    if (!QFile::copy(from + "/" + f, to + "/" + f)) return false;
  return true;
}

// The polyline's value at t (the later point where two share a time).
double valueAt(const std::vector<QPointF>& points, double t) {
  for (std::size_t i = 1; i < points.size(); ++i)
    if (points[i].x() >= t && points[i].x() > points[i - 1].x()) {
      const double f = (t - points[i - 1].x()) / (points[i].x() - points[i - 1].x());
      if (f >= 0) return points[i - 1].y() + f * (points[i].y() - points[i - 1].y());
    }
  return points.empty() ? 0 : points.back().y();
}

}  // namespace

class RunsTest : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName("tasp-test");
    QCoreApplication::setApplicationName("tasp-studio-runs-test");
    QSettings().clear();
  }

  // A zero-interval timer fires once per turn of the event loop: an export
  // that draws one frame per turn lets it fire at least once per frame; one
  // that loops on the GUI thread lets it fire not at all.
  void exportFramesKeepsTheEventLoopRunning() {
    MainWindow w;
    w.show();
    QVERIFY(w.openProject(kSussman));
    QVERIFY(planAndWait(w));
    const double duration = w.timeline()->plan()->duration;
    QVERIFY(duration > 1);
    QTemporaryDir dir;
    int ticks = 0;
    QTimer timer;
    timer.setInterval(0);
    connect(&timer, &QTimer::timeout, [&] { ++ticks; });
    timer.start();
    QString error;
    const int expected = static_cast<int>(std::floor(duration * 4)) + 1;
    const int n = w.exportFrames(dir.path(), 0, duration, 4, true, {}, &error);
    const int during = ticks;
    QCOMPARE(n, expected);
    QVERIFY2(during >= n,
             qPrintable(QString("%1 event-loop turns for %2 frames").arg(during).arg(n)));
    QCOMPARE(QDir(dir.path()).entryList(QDir::Files).size(), n);
  }

  // Cancel after a few frames: fewer frames than asked for, numbered from 0
  // without gaps, every one a whole PNG of the view's size, no temporary
  // files left behind.
  void cancellingAnExportLeavesOnlyWholeFrames() {
    MainWindow w;
    w.show();
    QVERIFY(w.openProject(kSussman));
    QVERIFY(planAndWait(w));
    const double duration = w.timeline()->plan()->duration;
    QTemporaryDir dir;
    QString error;
    FrameExporter* exporter = w.startFrameExport(dir.path(), 0, duration, 30, true, {}, &error);
    QVERIFY2(exporter, qPrintable(error));
    const int total = exporter->total();
    QVERIFY(total > 20);
    QSignalSpy finished(exporter, &FrameExporter::finished);
    connect(exporter, &FrameExporter::progress, exporter, [exporter](int written, int) {
      if (written >= 3) exporter->cancel();
    });
    QVERIFY(finished.wait(120000));
    const int written = finished.first().at(0).toInt();
    QVERIFY(finished.first().at(1).toBool());  // cancelled
    QVERIFY(finished.first().at(2).toString().isEmpty());
    QVERIFY2(written >= 3 && written < total,
             qPrintable(QString("%1 of %2 frames").arg(written).arg(total)));
    const QStringList files = QDir(dir.path()).entryList(QDir::Files | QDir::Hidden, QDir::Name);
    QCOMPARE(files.size(), written);
    const QSize size = w.sceneView()->grab().size();
    for (int i = 0; i < written; ++i) {
      QCOMPARE(files[i], QFileInfo(FrameExporter::framePath(dir.path(), i)).fileName());
      const QImage frame(FrameExporter::framePath(dir.path(), i));
      QVERIFY2(!frame.isNull(), qPrintable(files[i]));
      QCOMPARE(frame.size(), size);
    }
  }

  // Ctrl+F in an editor shows the bar with the find field focused; Enter
  // selects the next match; Ctrl+H adds the replace row; Replace All
  // replaces every occurrence (as many as the text has) in one undo step.
  void findAndReplaceInAnEditor() {
    MainWindow w;
    w.show();
    QVERIFY(w.openProject(kSussman));
    auto* editor = w.domainEditor();
    QVERIFY(editor);
    w.editorTabs()->setCurrentWidget(editor);
    // Shortcuts need the active window (Xvfb has no window manager to make it so).
    QApplication::setActiveWindow(&w);
    editor->setFocus();
    editor->setCursorPosition(0, 0);
    auto* bar = w.findBar();
    QVERIFY(!bar->isVisible());
    QTest::keyClick(editor, Qt::Key_F, Qt::ControlModifier);
    QVERIFY(bar->isVisible());
    QVERIFY(bar->findField()->hasFocus());
    QVERIFY(!bar->replaceField()->isVisible());

    const QString original = editor->text();
    const QString word = "holding";
    const int occurrences = static_cast<int>(original.count(word, Qt::CaseInsensitive));
    QVERIFY(occurrences >= 2);
    QTest::keyClicks(bar->findField(), word);
    QTest::keyClick(bar->findField(), Qt::Key_Return);
    QCOMPARE(editor->selectedText().toLower(), word);
    int line0, index0, l1, i1;
    editor->getSelection(&line0, &index0, &l1, &i1);
    // The first match from the top: its line is the first line holding it.
    QCOMPARE(line0, static_cast<int>(
                        original.left(original.indexOf(word, 0, Qt::CaseInsensitive)).count('\n')));
    QTest::keyClick(bar->findField(), Qt::Key_Return);
    int line1, index1;
    editor->getSelection(&line1, &index1, &l1, &i1);
    QVERIFY(line1 > line0 || (line1 == line0 && index1 > index0));

    QTest::keyClick(editor, Qt::Key_H, Qt::ControlModifier);
    QVERIFY(bar->replaceField()->isVisible());
    bar->replaceField()->setText("gripping");
    QCOMPARE(bar->replaceAll(), occurrences);
    QCOMPARE(editor->text().count(word, Qt::CaseInsensitive), 0);
    QCOMPARE(editor->text().count("gripping"), occurrences + original.count("gripping"));
    editor->undo();
    QCOMPARE(editor->text(), original);

    // Nothing to find: false, the selection stays.
    bar->findField()->setText("no-such-word-in-the-domain");
    QVERIFY(!bar->findNext());
  }

  // Two runs with different seeds: both in the Runs panel with their seed;
  // opening the first shows its plan again; comparing them lists the seed
  // as a difference and each run's own figures.
  void runHistoryRecordsOpensAndComparesRuns() {
    QTemporaryDir dir;
    QVERIFY(copySussman(dir.path()));
    MainWindow w;
    w.show();
    QVERIFY(w.openProject(dir.path() + "/project.yaml"));
    QVERIFY(planAndWait(w));
    QVERIFY(!w.setSetting("seed", "2"));
    QVERIFY(planAndWait(w));
    auto* history = w.runHistory();
    QCOMPARE(history->count(), 2);
    QCOMPARE(history->entry(0).outcome.record.settings.seed, std::uint64_t{1});
    QCOMPARE(history->entry(1).outcome.record.settings.seed, std::uint64_t{2});
    QCOMPARE(history->table()->topLevelItemCount(), 2);
    QCOMPARE(history->table()->topLevelItem(0)->text(3), QString("1"));
    QCOMPARE(history->table()->topLevelItem(1)->text(3), QString("2"));

    const auto& first = *history->entry(0).outcome.result->plan;
    const auto& second = *history->entry(1).outcome.result->plan;
    QVERIFY(w.openRun(0));
    const auto shown = w.timeline()->plan();
    QVERIFY(shown);
    QCOMPARE(shown->actions.size(), first.actions.size());
    for (std::size_t i = 0; i < first.actions.size(); ++i)
      QCOMPARE(shown->actions[i].text(), first.actions[i].text());
    QCOMPARE(shown->duration, first.duration);
    QCOMPARE(shown->seed, std::uint64_t{1});

    history->select({0, 1});
    QCOMPARE(history->selected(), (std::vector<int>{0, 1}));
    history->compare(0, 1);
    const auto rows = tasp::widgets::compareRuns(history->entry(0), history->entry(1));
    QCOMPARE(history->comparison()->rowCount(), static_cast<int>(rows.size()));
    auto row = [&](const QString& property) -> const tasp::widgets::RunDifference* {
      for (const auto& r : rows)
        if (r.property == property) return &r;
      return nullptr;
    };
    QVERIFY(row("setting seed") && row("setting seed")->differs());
    QCOMPARE(row("setting seed")->first, QString("1"));
    QCOMPARE(row("setting seed")->second, QString("2"));
    QVERIFY(row("setting time_limit") && !row("setting time_limit")->differs());
    QCOMPARE(row("actions")->first, QString::number(first.actions.size()));
    QCOMPARE(row("actions")->second, QString::number(second.actions.size()));
    QCOMPARE(row("actions")->differs(), first.actions.size() != second.actions.size());
    QCOMPARE(row("motion (s)")->first, QString::number(first.duration, 'f', 2));
    QVERIFY(row("learned facts"));
    // The rows that differ are bold in the table, the others not.
    for (int r = 0; r < history->comparison()->rowCount(); ++r)
      QCOMPARE(history->comparison()->item(r, 1)->font().bold(),
               rows[static_cast<std::size_t>(r)].differs());
  }

  // The plot shows the timeline's selected lane; each curve is the value the
  // world has at that time (tamp::worldAt), and the cursor is at the
  // timeline's time.
  void jointPlotFollowsTheSelectedLaneAndTheCursor() {
    MainWindow w;
    w.show();
    QVERIFY(w.openProject(kSussman));
    QVERIFY(planAndWait(w));
    auto* plot = w.jointPlot();
    const auto plan = w.timeline()->plan();
    QCOMPARE(plot->lanes(), w.timeline()->lanes());
    QVERIFY(!w.timeline()->selectedLane().isEmpty());
    QCOMPARE(plot->lane(), w.timeline()->selectedLane());
    for (const QString& lane : w.timeline()->lanes()) {
      w.timeline()->selectLane(lane);
      QCOMPARE(plot->lane(), lane);
      QVERIFY2(!plot->curves().empty(), qPrintable(lane));
      for (const auto& curve : plot->curves()) {
        QVERIFY(curve.points.size() >= 2);
        QCOMPARE(curve.points.back().x(), plan->duration);
        // Which robot has this variable: the lane's robot (its name starts the lane).
        int robot = -1, variable = -1;
        for (std::size_t r = 0; r < plan->scene->robots.size(); ++r) {
          const auto& inst = plan->scene->robots[r];
          if (!lane.startsWith(QString::fromStdString(inst.name))) continue;
          if (auto v = inst.model->findVariable(curve.variable.toStdString())) {
            robot = static_cast<int>(r);
            variable = *v;
          }
        }
        QVERIFY2(robot >= 0, qPrintable(curve.variable));
        for (int k = 0; k < 7; ++k) {
          const double t = (k + 0.37) / 7 * plan->duration;
          const auto world = tasp::tamp::worldAt(*plan, t);
          QVERIFY(world);
          const double expected = world->configuration(robot)[static_cast<std::size_t>(variable)];
          // Linear between waypoints, held where the lane rests: as playback.
          QVERIFY2(std::abs(valueAt(curve.points, t) - expected) < 1e-6,
                   qPrintable(QString("%1 at %2 s: plot %3, world %4")
                                  .arg(curve.variable)
                                  .arg(t)
                                  .arg(valueAt(curve.points, t))
                                  .arg(expected)));
        }
      }
    }
    // The cursor line is at the scrub position.
    w.timeline()->setTime(plan->duration / 3);
    QCOMPARE(plot->cursorTime(), w.timeline()->time());
    QLineSeries* cursor = nullptr;
    for (auto* s : plot->chart()->series())
      if (s->name() == "now") cursor = qobject_cast<QLineSeries*>(s);
    QVERIFY(cursor);
    QCOMPARE(cursor->count(), 2);
    QCOMPARE(cursor->at(0).x(), w.timeline()->time());
    QCOMPARE(cursor->at(1).x(), w.timeline()->time());
  }

  // A Scene form edit while the domain's tab is current, then Edit > Undo
  // (Ctrl+Z) from the form: the scene file's edit is undone, the domain
  // untouched.
  void undoAfterAFormEditUndoesItWhenItsTabIsNotCurrent() {
    QTemporaryDir dir;
    QVERIFY(copySussman(dir.path()));
    MainWindow w;
    w.show();
    QVERIFY(w.openProject(dir.path() + "/project.yaml"));
    auto* scene = w.editorFor(dir.filePath("scene.yaml"));
    auto* domain = w.domainEditor();
    QVERIFY(scene && domain);
    w.editorTabs()->setCurrentWidget(domain);
    const QString sceneText = scene->text(), domainText = domain->text();
    w.scenePanel()->select("a");
    auto* x = w.scenePanel()->field("x");
    QVERIFY(x);
    x->setValue(0.31);
    Q_EMIT x->editingFinished();
    QVERIFY(scene->text() != sceneText);
    QApplication::setActiveWindow(&w);  // focusWidget() is null in an inactive window
    // The user edits in the Scene panel, so it is the dock's visible tab (a
    // hidden widget cannot take the focus); the editor tab stays the domain.
    auto* sceneDock = w.panelDock("scene");
    QVERIFY(sceneDock);
    sceneDock->show();
    sceneDock->raise();
    QCoreApplication::processEvents();
    QVERIFY(x->isVisible());
    x->setFocus();
    QCOMPARE(QApplication::focusWidget(), static_cast<QWidget*>(x));
    QCOMPARE(w.editorTabs()->currentWidget(), static_cast<QWidget*>(domain));
    QAction* undo = nullptr;
    for (auto* menu : w.menuBar()->findChildren<QMenu*>())
      for (auto* a : menu->actions())
        if (a->shortcut() == QKeySequence(QKeySequence::Undo)) undo = a;
    QVERIFY(undo);
    undo->trigger();
    QCOMPARE(scene->text(), sceneText);
    QCOMPARE(domain->text(), domainText);
  }
};

QTEST_MAIN(RunsTest)
#include "runs_test.moc"
