// Scene and envelope authoring in the studio window (issue 5), in a real X
// server: the Scene panel moves objects and joints, the drag handle emits
// poses, the Envelope panel edits a skill and draws its envelopes; every
// edit is one text edit of the document's editor, only at the value, and
// the editor's undo takes it back, in the text and in 3D.
#include <Qsci/qsciscintilla.h>

#include <QAbstractButton>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFile>
#include <QMessageBox>
#include <QSignalSpy>
#include <QSlider>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>

#include "image_compare.hpp"
#include "main_window.hpp"
#include "tasp/widgets/envelope_panel.hpp"
#include "tasp/widgets/scene_panel.hpp"
#include "tasp/widgets/scene_view.hpp"

using tasp::studio::MainWindow;

namespace {

using tasp::guitest::differingPixels;

// The text with [begin, end) of `a` cut out must equal `b` with the same
// prefix and suffix cut out: the two differ only in one place, and that
// place is inside the line holding `needle`.
bool differOnlyIn(const QString& a, const QString& b, const QString& needle) {
  int p = 0;
  while (p < a.size() && p < b.size() && a[p] == b[p]) ++p;
  int s = 0;
  while (s < a.size() - p && s < b.size() - p && a[a.size() - 1 - s] == b[b.size() - 1 - s]) ++s;
  const int lineStart = b.lastIndexOf('\n', p) + 1;
  const int lineEnd = b.indexOf('\n', p);
  return b.mid(lineStart, lineEnd - lineStart).contains(needle) && a.size() - s >= p &&
         b.indexOf('\n', p) >= b.size() - s;
}

void save(const QImage& img, const QString& name) {
  img.save(QString(TASP_ARTIFACTS) + "/authoring-" + name + ".png");
}

}  // namespace

class AuthoringTest : public QObject {
  Q_OBJECT

  QTemporaryDir dir_;
  QString project_;

  void commit(QDoubleSpinBox* b, double v) {
    b->setValue(v);
    Q_EMIT b->editingFinished();
  }

 private Q_SLOTS:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName("tasp-test");
    QCoreApplication::setApplicationName("tasp-authoring-test");
    QSettings().clear();
    // A copy of the fixture: edits are never saved, but nothing here may
    // touch the repository's files.
    QVERIFY(dir_.isValid());
    const QString src = QString(TASP_TEST_DATA) + "/projects/mini";
    for (const QString& sub : {QString("."), QString("paths"), QString("skills")}) {
      QDir().mkpath(dir_.path() + "/" + sub);
      for (const QString& f : QDir(src + "/" + sub).entryList(QDir::Files))
        QVERIFY(QFile::copy(src + "/" + sub + "/" + f, dir_.path() + "/" + sub + "/" + f));
    }
    QFile::setPermissions(dir_.filePath("skills/wipe"), QFile::permissions(src + "/skills/wipe"));
    project_ = dir_.filePath("project.yaml");
  }

  void objectPoseEditIsOneUndoableTextEdit() {
    MainWindow w;
    w.resize(1280, 800);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(w.openProject(project_));
    auto* sceneEditor = w.editorFor(dir_.filePath("scene.yaml"));
    QVERIFY(sceneEditor);
    const QString original = sceneEditor->text();
    const QImage before = w.sceneView()->grab();

    w.scenePanel()->select("f1");
    QVERIFY(w.scenePanel()->field("x"));
    commit(w.scenePanel()->field("x"), -0.5);
    const QString edited = sceneEditor->text();
    QVERIFY2(edited.contains("pose: {xyz: [-0.5, 1.5, 0.25]}"), qPrintable(edited));
    QVERIFY(differOnlyIn(original, edited, "pose: {xyz: [-0.5"));
    QVERIFY(edited.startsWith("# project_test fixture"));  // the comment is still there
    w.reloadEditedDocuments();
    const QImage moved = w.sceneView()->grab();
    save(moved, "moved-table");
    QVERIFY2(differingPixels(before, moved) > 300, "the table did not move in 3D");

    sceneEditor->undo();
    QCOMPARE(sceneEditor->text(), original);
    w.reloadEditedDocuments();
    const QImage undone = w.sceneView()->grab();
    QVERIFY2(differingPixels(before, undone) < 50, "undo did not put the table back in 3D");
    sceneEditor->redo();
    QCOMPARE(sceneEditor->text(), edited);
  }

  void jointSliderMovesTheDoor() {
    MainWindow w;
    w.resize(1280, 800);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(w.openProject(project_));
    auto* sceneEditor = w.editorFor(dir_.filePath("scene.yaml"));
    const QString original = sceneEditor->text();
    const QImage before = w.sceneView()->grab();
    w.scenePanel()->select("d1/panel");  // a link selects its furniture
    QCOMPARE(w.scenePanel()->selected(), QString("d1"));
    QSlider* s = w.scenePanel()->slider("hinge");
    QVERIFY(s);
    // Dragged: live in 3D, the file untouched until the release.
    s->setSliderDown(true);
    s->setValue(s->maximum());
    const QImage open = w.sceneView()->grab();
    save(open, "door-slider");
    QVERIFY2(differingPixels(before, open) > 300, "the door did not turn");
    QCOMPARE(sceneEditor->text(), original);
    s->setSliderDown(false);  // emits sliderReleased: the commit
    const QString edited = sceneEditor->text();
    QVERIFY(edited != original);
    QVERIFY(differOnlyIn(original, edited, "joints: {hinge: "));
    sceneEditor->undo();
    QCOMPARE(sceneEditor->text(), original);
  }

  void dragHandleEmitsPoses() {
    MainWindow w;
    w.resize(1280, 800);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(w.openProject(project_));
    auto* view = w.sceneView();
    QSignalSpy picked(view, &tasp::widgets::SceneView::picked);
    // A click on the table, a static body, selects it but puts no handle
    // on it: a wall or a table is not dragged off by a stray click.
    save(view->grab(), "before-click");  // a first frame: the camera has its viewport
    const auto table = view->project({1.2, 1.3, 0.25});
    QVERIFY(table);
    QTest::mouseClick(view, Qt::LeftButton, {}, table->toPoint());
    QCOMPARE(picked.count(), 1);
    QCOMPARE(picked.first().first().toString(), QString("f1"));
    QCOMPARE(w.scenePanel()->selected(), QString("f1"));
    QVERIFY(view->manipulated().empty());
    QVERIFY(!view->handleFrame());
    // The eraser on it is movable: a click gives it the handle.
    view->focusOn({"e1"});
    (void)view->grab();  // picking uses the near plane of the last frame drawn
    const auto centre = view->project({1, 1.5, 0.525});
    QVERIFY(centre);
    QTest::mouseClick(view, Qt::LeftButton, {}, centre->toPoint());
    QCOMPARE(picked.count(), 2);
    QCOMPARE(picked.last().first().toString(), QString("e1"));
    QCOMPARE(QString::fromStdString(view->manipulated()), QString("e1"));
    const auto frame = view->handleFrame();
    QVERIFY(frame);
    const QImage withHandle = view->grab();
    save(withHandle, "handle");
    // Grab the x arrow near its tip and pull it along the arrow on screen.
    const double len = (*frame)[3];
    const auto o = view->project({(*frame)[0], (*frame)[1], (*frame)[2]});
    const auto tip = view->project({(*frame)[0] + 0.8 * len, (*frame)[1], (*frame)[2]});
    QVERIFY(o && tip);
    QCOMPARE(view->handleAt(*tip), QString("tx"));
    QSignalSpy dragged(view, &tasp::widgets::SceneView::poseDragged);
    const QPointF dir = *tip - *o;
    QTest::mousePress(view, Qt::LeftButton, {}, tip->toPoint());
    QTest::mouseMove(view, (*tip + dir * 0.5).toPoint());
    QTest::mouseMove(view, (*tip + dir).toPoint());
    QTest::mouseRelease(view, Qt::LeftButton, {}, (*tip + dir).toPoint());
    QVERIFY(dragged.count() >= 2);
    const auto last = dragged.last();
    QCOMPARE(last.at(0).toString(), QString("e1"));
    QVERIFY(last.at(7).toBool());  // finished
    // About one arrow length further along x; y and z unchanged.
    QVERIFY2(std::abs(last.at(1).toDouble() - (1 + len)) < 0.25 * len,
             qPrintable(QString::number(last.at(1).toDouble())));
    QVERIFY(std::abs(last.at(2).toDouble() - 1.5) < 1e-9);
    QVERIFY(std::abs(last.at(3).toDouble() - 0.525) < 1e-9);
    // The drag went through the Scene panel into the file.
    auto* sceneEditor = w.editorFor(dir_.filePath("scene.yaml"));
    QVERIFY2(sceneEditor->text().contains(
                 "pose: {xyz: [" +
                 QString::fromStdString(tasp::project::yamlNumber(last.at(1).toDouble())) +
                 ", 1.5, 0.525]}"),
             qPrintable(sceneEditor->text()));
    save(view->grab(), "handle-dragged");
    // Elsewhere a drag orbits: no pose.
    dragged.clear();
    QTest::mousePress(view, Qt::LeftButton, {}, QPoint(40, 40));
    QTest::mouseMove(view, QPoint(140, 60));
    QTest::mouseRelease(view, Qt::LeftButton, {}, QPoint(140, 60));
    QCOMPARE(dragged.count(), 0);
  }

  void envelopeEditsAndOverlays() {
    MainWindow w;
    w.resize(1280, 800);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(w.openProject(project_));
    // The whole scene in view (the default one frames the robot and the
    // goal's objects; the widened region reaches past them).
    w.sceneView()->setStory({});
    auto* projectEditor = w.editorFor(project_);
    QVERIFY(projectEditor);
    const QString original = projectEditor->text();
    const QImage before = w.sceneView()->grab();
    w.envelopePanel()->selectSkill("OpenDoor");
    QVERIFY(w.envelopePanel()->overlays().size() >= 3);  // region, robot, target, door
    QCOMPARE(w.envelopePanel()->binding().at("?d"), std::string("d1"));
    QCOMPARE(w.sceneView()->overlayCount(), w.envelopePanel()->overlays().size());
    const QImage shown = w.sceneView()->grab();
    save(shown, "envelope-opendoor");
    QVERIFY2(differingPixels(before, shown) > 300, "no envelope drawn");

    auto* xmin = w.envelopePanel()->field("initiation.base.x.min");
    QVERIFY(xmin);
    commit(xmin, 0.5);
    const QString edited = projectEditor->text();
    QVERIFY2(edited.contains("base: {relative_to: ?d, x: [0.5, 0.9], y: [0.2, 0.5]"),
             qPrintable(edited));
    QVERIFY(differOnlyIn(original, edited, "x: [0.5, 0.9]"));
    w.reloadEditedDocuments();
    QCOMPARE(w.envelopePanel()->field("initiation.base.x.min")->value(), 0.5);
    const QImage wider = w.sceneView()->grab();
    save(wider, "envelope-wider");
    QVERIFY2(differingPixels(shown, wider) > 20, "the region did not grow");
    projectEditor->undo();
    QCOMPARE(projectEditor->text(), original);

    // A termination value that is not written yet is added to its mapping.
    w.envelopePanel()->selectSkill("GoTo");
    auto* tol = w.envelopePanel()->field("termination.base.yaw_tolerance");
    QVERIFY(tol);
    commit(tol, 0.4);
    QVERIFY(projectEditor->text().contains("yaw_tolerance: 0.4"));
    projectEditor->undo();
    QCOMPARE(projectEditor->text(), original);
  }

  // "Trust this project's programs?" (issue 15): the fixture's Wipe skill
  // runs skills/wipe; opening the project shows its exact command line, and
  // "Trust" writes it to the trust file `tasp execute` reads.
  void trustDialogShowsTheCommandLinesAndWritesTheTrustFile() {
    const QByteArray oldConfig = qgetenv("XDG_CONFIG_HOME");
    qputenv("XDG_CONFIG_HOME", dir_.filePath("config").toUtf8());
    MainWindow w;
    w.resize(1280, 800);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(w.openProject(project_));
    QMessageBox* box = nullptr;
    QTRY_VERIFY((box = w.findChild<QMessageBox*>("dialog.trust-programs")) != nullptr);
    const QString line = QDir::cleanPath(dir_.filePath("skills/wipe")) + " --fast 'two words'";
    QVERIFY2(box->informativeText().contains(line), qPrintable(box->informativeText()));
    auto* trust = box->findChild<QAbstractButton*>("button.trust");
    QVERIFY(trust);
    trust->click();
    QFile file(dir_.filePath("config/tasp/trusted-programs"));
    QVERIFY(file.open(QIODevice::ReadOnly));
    const QStringList lines = QString::fromUtf8(file.readAll()).split('\n');
    QVERIFY2(lines.contains(line), qPrintable(lines.join('\n')));
    // Trusted now: no second dialog.
    QTRY_VERIFY(!w.findChild<QMessageBox*>("dialog.trust-programs"));
    QCOMPARE(w.offerTrust(), nullptr);
    if (oldConfig.isNull())
      qunsetenv("XDG_CONFIG_HOME");
    else
      qputenv("XDG_CONFIG_HOME", oldConfig);
  }
};

QTEST_MAIN(AuthoringTest)
#include "authoring_test.moc"
