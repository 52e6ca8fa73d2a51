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

#include "frame_exporter.hpp"
#include "main_window.hpp"
#include "tasp/tamp/tamp.hpp"
#include "tasp/widgets/plan_runner.hpp"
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
};

QTEST_MAIN(RunsTest)
#include "runs_test.moc"
