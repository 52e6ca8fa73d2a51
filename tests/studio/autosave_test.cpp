// Autosave copies are the unsaved work a crash would lose, and only that: a
// document undone back to its saved text leaves no copy behind to be
// offered ("did not close cleanly") on the next start.
#include <Qsci/qsciscintilla.h>

#include <QDir>
#include <QFile>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

#include "main_window.hpp"
#include "tasp/widgets/pddl_editor.hpp"

using tasp::studio::MainWindow;

namespace {

const QString kProjects = TASP_PROJECTS;

bool copySussman(const QString& to) {
  const QString from = kProjects + "/panda-sussman";
  for (const QString& f : QDir(from).entryList(QDir::Files))
    if (!QFile::copy(from + "/" + f, to + "/" + f)) return false;
  return true;
}

}  // namespace

class AutosaveTest : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName("tasp-test");
    QCoreApplication::setApplicationName("tasp-studio-autosave-test");
    QSettings().clear();
  }

  void anEditUndoneToTheSavedTextLeavesNoAutosave() {
    QTemporaryDir dir;
    QVERIFY(copySussman(dir.path()));
    MainWindow w;
    w.show();
    QVERIFY(w.openProject(dir.filePath("project.yaml")));
    auto* e = w.domainEditor();
    QVERIFY(e);
    const QString autosave = dir.filePath(".domain.pddl.tasp-autosave");
    const QString saved = e->text();
    e->setCursorPosition(0, 0);
    e->insert("; an edit\n");  // typed: undoable (append() empties the undo buffer)
    w.autosave();
    QVERIFY(QFile::exists(autosave));  // unsaved work: kept
    for (int i = 0; i < 10 && e->text() != saved; ++i) e->undo();
    QCOMPARE(e->text(), saved);
    w.autosave();
    QVERIFY2(!QFile::exists(autosave), "the autosave of an edit undone is left behind");
  }
};

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  AutosaveTest test;
  QTEST_SET_MAIN_SOURCE_PATH
  return QTest::qExec(&test, argc, argv);
}

#include "autosave_test.moc"
