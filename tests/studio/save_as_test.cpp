// File > Save As re-points the project: saving the project file under
// another name makes that file the project the next run loads; saving its
// domain, problem or scene under another name writes the new name into the
// project file (one undo step), so the next run reads the new file.
#include <Qsci/qsciscintilla.h>

#include <QDir>
#include <QFile>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

#include "main_window.hpp"
#include "tasp/widgets/plan_runner.hpp"

using tasp::studio::MainWindow;

namespace {

const QString kProjects = TASP_PROJECTS;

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

bool runAndWait(MainWindow& w) {
  QSignalSpy done(&w, &MainWindow::runFinished);
  return w.run() && done.wait(600000) && done.first().first().toBool();
}

}  // namespace

class SaveAsTest : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName("tasp-test");
    QCoreApplication::setApplicationName("tasp-studio-save-as-test");
    QSettings().clear();
  }

  void theProjectSavedAsAnotherFileIsTheOneThatRuns() {
    QTemporaryDir dir;
    QVERIFY(copySussman(dir.path()));
    const QString project = dir.filePath("project.yaml"), other = dir.filePath("other.yaml");
    MainWindow w;
    w.setPackagePaths({kProjects + "/models"});
    w.show();
    QVERIFY(w.openProject(project));
    auto* e = w.editorFor(project);
    QVERIFY(e);
    e->selectAll();
    e->replaceSelectedText(fileText(project).replace("seed: 1\n", "seed: 7\n"));
    QVERIFY(w.saveAs(project, other));
    QCOMPARE(w.projectPath(), other);
    QVERIFY(fileText(project).contains("seed: 1\n"));  // the old file as it was
    QVERIFY(runAndWait(w));
    QCOMPARE(w.runner()->last()->record.settings.seed, 7u);
    QVERIFY(w.windowTitle().contains("other.yaml"));
  }

  void aDomainSavedAsAnotherFileIsNamedInTheProject() {
    QTemporaryDir dir;
    QVERIFY(copySussman(dir.path()));
    const QString project = dir.filePath("project.yaml");
    MainWindow w;
    w.setPackagePaths({kProjects + "/models"});
    w.show();
    QVERIFY(w.openProject(project));
    const QString domain = dir.filePath("domain.pddl"), renamed = dir.filePath("domain2.pddl");
    QVERIFY(w.editorFor(domain));
    QVERIFY(w.saveAs(domain, renamed));
    auto* p = w.editorFor(project);
    QVERIFY(p);
    QVERIFY2(p->text().contains("domain: domain2.pddl\n"), qPrintable(p->text()));
    QVERIFY(p->isModified());
    QVERIFY(runAndWait(w));  // saves the project file, loads domain2.pddl
    QCOMPARE(QString::fromStdString(w.loaded()->project->domainFile), QString("domain2.pddl"));
    QVERIFY(fileText(project).contains("domain: domain2.pddl\n"));
  }
};

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  SaveAsTest test;
  QTEST_SET_MAIN_SOURCE_PATH
  return QTest::qExec(&test, argc, argv);
}

#include "save_as_test.moc"
