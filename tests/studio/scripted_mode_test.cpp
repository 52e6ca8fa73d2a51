// The scripted mode of tasp-studio (`PROJECT [--plan] --screenshot F.png`),
// run as a child process the way scripts and CI run it: it never waits on a
// dialog, does not depend on the user's saved layout or theme, applies
// --size exactly, refuses bad arguments with exit 31 naming them, prints the
// run's summary on stdout, and answers --help/--version without a display.
#include <QDir>
#include <QFile>
#include <QProcess>
#include <QProcessEnvironment>
#include <QRegularExpression>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

#include "image_compare.hpp"
#include "main_window.hpp"

using tasp::studio::MainWindow;

namespace {

const QString kProjects = TASP_PROJECTS;
const QString kSussman = kProjects + "/panda-sussman/project.yaml";

struct Outcome {
  bool finished = false;
  int code = -1;
  QString out, err;
};

// Runs tasp-studio with a private configuration folder (so the user's
// QSettings play no part unless a test writes some there). A child that does
// not end within `seconds` is killed and reported as not finished: a hang is
// the defect these tests look for, so it must not hang the suite.
Outcome runStudio(const QStringList& args, const QString& configHome, int seconds = 120,
                  const QProcessEnvironment& base = QProcessEnvironment::systemEnvironment()) {
  QProcessEnvironment env = base;
  env.insert("XDG_CONFIG_HOME", configHome);
  env.remove("TASP_STUDIO_RECOVER");  // the autosave answer must not come from here
  QProcess p;
  p.setProcessEnvironment(env);
  p.start(TASP_STUDIO, args);
  Outcome o;
  if (!p.waitForStarted(30000)) return o;
  o.finished = p.waitForFinished(seconds * 1000);
  if (!o.finished) {
    p.kill();
    p.waitForFinished(30000);
  }
  o.code = p.exitCode();
  o.out = QString::fromLocal8Bit(p.readAllStandardOutput());
  o.err = QString::fromLocal8Bit(p.readAllStandardError());
  return o;
}

bool copyProject(const QString& from, const QString& to) {
  for (const QString& f : QDir(from).entryList(QDir::Files))
    if (!QFile::copy(from + "/" + f, to + "/" + f)) return false;
  return true;
}

}  // namespace

class ScriptedModeTest : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName("tasp-test");
    QCoreApplication::setApplicationName("tasp-studio-scripted-test");
  }

  // --help and --version are answered before any display is needed.
  void helpAndVersionNeedNoDisplay() {
    QTemporaryDir config;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.remove("DISPLAY");
    env.remove("WAYLAND_DISPLAY");
    env.remove("QT_QPA_PLATFORM");
    const Outcome help = runStudio({"--help"}, config.path(), 60, env);
    QVERIFY2(help.finished, "--help did not end");
    QVERIFY2(help.code == 0, qPrintable(help.err));
    QVERIFY(help.out.contains("--screenshot"));
    QVERIFY(help.out.contains("--size"));
    const Outcome version = runStudio({"--version"}, config.path(), 60, env);
    QVERIFY2(version.finished, "--version did not end");
    QVERIFY2(version.code == 0, qPrintable(version.err));
    QVERIFY2(version.out.startsWith("tasp-studio "), qPrintable(version.out));
  }

  // A missing project is an error on stderr and exit 31, not a dialog.
  void aMissingProjectEndsWithAnExitCode() {
    QTemporaryDir dir;
    const QString missing = dir.filePath("no-such-project/project.yaml");
    const Outcome o = runStudio({missing, "--screenshot", dir.filePath("x.png")}, dir.path(), 60);
    QVERIFY2(o.finished, "tasp-studio waited (a dialog?) on a missing project");
    QCOMPARE(o.code, 31);
    QVERIFY2(o.err.contains("no-such-project"), qPrintable(o.err));
    QVERIFY(!QFile::exists(dir.filePath("x.png")));
  }

  // A leftover autosave (a crashed session's) neither blocks a scripted run
  // nor is consumed by it: it stays for the next interactive session.
  void aLeftoverAutosaveDoesNotBlockAScriptedRun() {
    QTemporaryDir dir;
    QVERIFY(copyProject(kProjects + "/panda-sussman", dir.path()));
    QFile domain(dir.filePath("domain.pddl"));
    QVERIFY(domain.open(QIODevice::ReadOnly));
    const QByteArray leftover = domain.readAll() + "\n; a crashed session's edit\n";
    domain.close();
    const QString autosave = dir.filePath(".domain.pddl.tasp-autosave");
    QFile a(autosave);
    QVERIFY(a.open(QIODevice::WriteOnly));
    a.write(leftover);
    a.close();
    const QString out = dir.filePath("shot.png");
    const Outcome o = runStudio({dir.filePath("project.yaml"), "--package-path",
                                 kProjects + "/models", "--plan", "--screenshot", out},
                                dir.path());
    QVERIFY2(o.finished, "a leftover autosave blocked the scripted run");
    QVERIFY2(o.code == 0, qPrintable(o.err));
    QVERIFY(!QImage(out).isNull());
    QVERIFY2(QFile::exists(autosave), "the scripted run deleted the autosave");
    QFile again(autosave);
    QVERIFY(again.open(QIODevice::ReadOnly));
    QCOMPARE(again.readAll(), leftover);
  }

  // The user's saved window geometry, dock layout and dark theme do not
  // change a scripted screenshot, and --size is the image's size exactly.
  void savedLayoutAndThemeDoNotChangeTheScreenshot() {
    QTemporaryDir clean, user;
    {
      // What a user's session leaves: a big window, the dark theme.
      MainWindow w;
      w.resize(1600, 981);
      w.show();
      QVERIFY(QTest::qWaitForWindowExposed(&w));
      QDir().mkpath(user.filePath("tasp"));
      QSettings st(user.filePath("tasp/tasp-studio.conf"), QSettings::IniFormat);
      st.setValue("window/geometry", w.saveGeometry());
      st.setValue("window/state", w.saveState());
      st.setValue("window/dark", true);
      st.sync();
      QCOMPARE(st.status(), QSettings::NoError);
    }
    const QString a = clean.filePath("a.png"), b = user.filePath("b.png");
    const Outcome oa = runStudio({kSussman, "--screenshot", a, "--size", "1280x800"}, clean.path());
    const Outcome ob = runStudio({kSussman, "--screenshot", b, "--size", "1280x800"}, user.path());
    QVERIFY(oa.finished && ob.finished);
    QVERIFY2(oa.code == 0, qPrintable(oa.err));
    QVERIFY2(ob.code == 0, qPrintable(ob.err));
    const QImage ia(a), ib(b);
    QCOMPARE(ia.size(), QSize(1280, 800));
    QCOMPARE(ib.size(), QSize(1280, 800));
    ib.save(QString(TASP_ARTIFACTS) + "/scripted-with-user-settings.png");
    // Same window, same theme: only incidental pixels (a caret) may differ.
    const int differ = tasp::guitest::differingPixels(ia, ib);
    QVERIFY2(differ < ia.width() * ia.height() / 100,
             qPrintable(QString("%1 pixels differ").arg(differ)));
  }

  // stdout carries what the status bar says after the run.
  void theRunSummaryIsPrintedOnStdout() {
    QTemporaryDir dir;
    MainWindow w;
    QVERIFY(w.openProject(kSussman));
    const auto seed = w.settings().seed;
    const Outcome o =
        runStudio({kSussman, "--plan", "--screenshot", dir.filePath("s.png")}, dir.path());
    QVERIFY(o.finished);
    QVERIFY2(o.code == 0, qPrintable(o.err));
    const QRegularExpression summary(
        R"(Solved: (\d+) actions \(run (\d+), seed (\d+), ([0-9.]+) s\))");
    const auto m = summary.match(o.out);
    QVERIFY2(m.hasMatch(), qPrintable("stdout: " + o.out));
    QVERIFY(m.captured(1).toInt() > 0);
    QCOMPARE(m.captured(2).toInt(), 1);
    QCOMPARE(m.captured(3).toULongLong(), static_cast<qulonglong>(seed));
  }

  // Qt's own options still reach QApplication (the man page promises it).
  void qtsOwnOptionsAreAccepted() {
    QTemporaryDir dir;
    const QString out = dir.filePath("fusion.png");
    const Outcome o = runStudio({kSussman, "-style", "fusion", "--screenshot", out}, dir.path());
    QVERIFY(o.finished);
    QVERIFY2(o.code == 0, qPrintable(o.err));
    QVERIFY(!QImage(out).isNull());
  }

  void badArgumentsExit31NamingThem_data() {
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<QString>("named");
    QTest::newRow("action zero") << QStringList{"--plan", "--action", "0"} << "--action";
    QTest::newRow("action text") << QStringList{"--plan", "--action", "x"} << "--action";
    QTest::newRow("action past the plan")
        << QStringList{"--plan", "--action", "9999"} << "--action";
    QTest::newRow("time text") << QStringList{"--plan", "--time", "abc"} << "--time";
    QTest::newRow("time negative") << QStringList{"--plan", "--time", "-1"} << "--time";
    QTest::newRow("time nan") << QStringList{"--plan", "--time", "nan"} << "--time";
    QTest::newRow("time and action")
        << QStringList{"--plan", "--time", "1", "--action", "1"} << "--time";
    QTest::newRow("action without plan") << QStringList{"--action", "1"} << "--action";
    QTest::newRow("size half") << QStringList{"--size", "1280x"} << "--size";
    QTest::newRow("unknown option") << QStringList{"--bogus"} << "--bogus";
  }

  void badArgumentsExit31NamingThem() {
    QFETCH(QStringList, args);
    QFETCH(QString, named);
    QTemporaryDir dir;
    const QString out = dir.filePath("x.png");
    const Outcome o = runStudio(QStringList{kSussman, "--screenshot", out} + args, dir.path());
    QVERIFY(o.finished);
    QCOMPARE(o.code, 31);
    QVERIFY2(o.err.contains(named), qPrintable(o.err));
    QVERIFY(!QFile::exists(out));
  }
};

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  ScriptedModeTest test;
  QTEST_SET_MAIN_SOURCE_PATH
  return QTest::qExec(&test, argc, argv);
}

#include "scripted_mode_test.moc"
