// Files changed on disk by another program are noticed (QFileSystemWatcher)
// and a save asks before it overwrites them: Cancel keeps the other
// program's text on disk, Overwrite writes the editor's.
#include <Qsci/qsciscintilla.h>

#include <QDir>
#include <QFile>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTimer>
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

QString fileText(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? QString::fromUtf8(f.readAll()) : QString();
}

bool writeText(const QString& path, const QString& text) {
  QFile f(path);
  return f.open(QIODevice::WriteOnly | QIODevice::Truncate) && f.write(text.toUtf8()) >= 0;
}

// Clicks the button labelled `label` of the next message box that opens;
// `asked` says whether one did.
void answerNextMessageBox(const QString& label, bool* asked) {
  *asked = false;
  auto* poll = new QTimer;
  poll->setInterval(20);
  QObject::connect(poll, &QTimer::timeout, poll, [poll, label, asked] {
    auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
    if (!box) return;
    for (auto* b : box->buttons())
      if (b->text().remove('&') == label) {
        *asked = true;
        b->click();
      }
    poll->deleteLater();
  });
  poll->start();
  QTimer::singleShot(30000, poll, &QObject::deleteLater);
}

}  // namespace

class DiskChangeTest : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName("tasp-test");
    QCoreApplication::setApplicationName("tasp-studio-disk-change-test");
    QSettings().clear();
  }

  void aSaveDoesNotSilentlyOverwriteAFileChangedOnDisk() {
    QTemporaryDir dir;
    QVERIFY(copySussman(dir.path()));
    MainWindow w;
    w.show();
    QVERIFY(w.openProject(dir.filePath("project.yaml")));
    const QString domain = dir.filePath("domain.pddl");
    auto* e = w.domainEditor();
    QVERIFY(e);
    const QString original = fileText(domain);
    e->append("; mine\n");
    QVERIFY(writeText(domain, original + "; theirs\n"));
    QTRY_VERIFY_WITH_TIMEOUT(w.logPanel()->toPlainText().contains("changed on disk"), 10000);
    bool asked = false;
    answerNextMessageBox("Cancel", &asked);
    QVERIFY(!w.saveAll());
    QVERIFY(asked);
    QVERIFY(fileText(domain).contains("; theirs"));
    QVERIFY(!fileText(domain).contains("; mine"));
    answerNextMessageBox("Overwrite", &asked);
    QVERIFY(w.saveAll());
    QVERIFY(asked);
    QVERIFY(fileText(domain).contains("; mine"));
    // Our own save is not an outside change: the next save asks nothing.
    e->append("; again\n");
    answerNextMessageBox("Cancel", &asked);
    QVERIFY(w.saveAll());
    QVERIFY(!asked);
  }
};

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  DiskChangeTest test;
  QTEST_SET_MAIN_SOURCE_PATH
  return QTest::qExec(&test, argc, argv);
}

#include "disk_change_test.moc"
