// The planner settings have one source of truth, the project file's text:
// the Planner form writes into it (one undo step of its editor, so it is
// saved and not lost), an edit of the text is what F5 plans with, and a
// project file that does not load is refused, not replaced by defaults.
#include <Qsci/qsciscintilla.h>

#include <QDir>
#include <QFile>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTreeWidget>
#include <QtTest>

#include "main_window.hpp"
#include "tasp/widgets/plan_runner.hpp"

using tasp::studio::MainWindow;

namespace {

const QString kProjects = TASP_PROJECTS;

// A copy of panda-sussman (seed 1 in its file) the test may edit and save.
bool copySussman(const QString& to) {
  const QString from = kProjects + "/panda-sussman";
  for (const QString& f : QDir(from).entryList(QDir::Files))
    if (!QFile::copy(from + "/" + f, to + "/" + f)) return false;
  return true;
}

QString fileText(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? QString::fromUtf8(f.readAll()) : QString();
}

bool writeText(const QString& path, const QString& text) {
  QFile f(path);
  return f.open(QIODevice::WriteOnly | QIODevice::Truncate) && f.write(text.toUtf8()) >= 0;
}

// Replaces the editor's whole text as typing would (undoable).
void retype(QsciScintilla* e, const QString& text) {
  e->selectAll();
  e->replaceSelectedText(text);
}

// Runs and waits; the seed of the run that finished, or nullopt.
std::optional<std::uint64_t> runSeed(MainWindow& w) {
  QSignalSpy done(&w, &MainWindow::runFinished);
  if (!w.run()) return std::nullopt;
  if (!done.wait(600000) || !w.runner()->last()) return std::nullopt;
  return w.runner()->last()->record.settings.seed;
}

}  // namespace

class PlannerSettingsTest : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName("tasp-test");
    QCoreApplication::setApplicationName("tasp-studio-settings-test");
    QSettings().clear();
  }

  void theSeedTypedInTheProjectFileIsTheSeedThatRuns() {
    QTemporaryDir dir;
    QVERIFY(copySussman(dir.path()));
    const QString project = dir.filePath("project.yaml");
    MainWindow w;
    w.setPackagePaths({kProjects + "/models"});
    w.show();
    QVERIFY(w.openProject(project));
    QCOMPARE(w.settings().seed, 1u);
    auto* e = w.editorFor(project);
    QVERIFY(e);
    QVERIFY(e->text().contains("seed: 1\n"));
    retype(e, e->text().replace("seed: 1\n", "seed: 7\n"));
    const auto seed = runSeed(w);
    QVERIFY(seed);
    QCOMPARE(*seed, 7u);
    QCOMPARE(w.settings().seed, 7u);  // and the form shows it
  }

  void aFormEditIsWrittenIntoTheProjectFileAsOneUndoStep() {
    QTemporaryDir dir;
    QVERIFY(copySussman(dir.path()));
    const QString project = dir.filePath("project.yaml");
    MainWindow w;
    w.setPackagePaths({kProjects + "/models"});
    w.show();
    QVERIFY(w.openProject(project));
    auto* e = w.editorFor(project);
    QVERIFY(e);
    const QString original = e->text();
    QVERIFY(!w.setSetting("seed", "9"));
    QVERIFY2(e->text().contains("seed: 9\n"), qPrintable(e->text()));
    QVERIFY(e->isModified());
    // Everything else of the file as it was (comments included).
    QCOMPARE(QString(e->text()).replace("seed: 9\n", "seed: 1\n"), original);
    e->undo();
    QCOMPARE(e->text(), original);
    e->redo();
    QVERIFY(w.saveAll());
    QVERIFY(fileText(project).contains("seed: 9\n"));
    const auto seed = runSeed(w);
    QVERIFY(seed);
    QCOMPARE(*seed, 9u);
  }

  void aBrokenProjectFileRefusesToRunWithALocatedError() {
    QTemporaryDir dir;
    QVERIFY(copySussman(dir.path()));
    const QString project = dir.filePath("project.yaml");
    MainWindow w;
    w.setPackagePaths({kProjects + "/models"});
    w.show();
    QVERIFY(w.openProject(project));
    auto* e = w.editorFor(project);
    QVERIFY(e);
    retype(e, e->text().replace("seed: 1\n", "seed: [1\n"));
    QVERIFY(!w.run());
    QVERIFY(!w.runner()->last());  // nothing was planned
    bool located = false;
    for (const QString& line : w.problemLines())
      located = located || line.contains(QRegularExpression("project\\.yaml:\\d+:\\d+: error"));
    QVERIFY2(located, qPrintable(w.problemLines().join("\n")));
  }

  // A project file broken on disk, fixed in its editor: the run uses the
  // fixed text's settings, not built-in defaults.
  void aProjectFileFixedInTheEditorRunsWithItsSettings() {
    QTemporaryDir dir;
    QVERIFY(copySussman(dir.path()));
    const QString project = dir.filePath("project.yaml");
    const QString good = fileText(project);
    QVERIFY(writeText(project, QString(good).replace("seed: 1\n", "seed: [1\n")));
    MainWindow w;
    w.setPackagePaths({kProjects + "/models"});
    w.show();
    QVERIFY(w.openProject(project));
    QVERIFY(w.loaded() && !w.loaded()->ok());
    auto* e = w.editorFor(project);
    QVERIFY(e);
    retype(e, QString(good).replace("seed: 1\n", "seed: 7\n"));
    const auto seed = runSeed(w);
    QVERIFY(seed);
    QCOMPARE(*seed, 7u);
  }
};

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  PlannerSettingsTest test;
  QTEST_SET_MAIN_SOURCE_PATH
  return QTest::qExec(&test, argc, argv);
}

#include "planner_settings_test.moc"
