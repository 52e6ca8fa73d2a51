// PddlEditor: live diagnostics with squiggles, completion, outline, comment
// toggling and go to definition on the Spot project's real PDDL.

#include <QDir>
#include <QFile>
#include <QRandomGenerator>
#include <QSignalSpy>
#include <QTest>
#include <QToolTip>
#include <tuple>

#include "tasp/widgets/pddl_editor.hpp"

using tasp::widgets::EditorDiagnostic;
using tasp::widgets::OutlineItem;
using tasp::widgets::PddlEditor;

namespace {

const QString kDomainPath = QStringLiteral(TASP_PROJECTS "/spot-erase-board/domain.pddl");
const QString kProblemPath = QStringLiteral(TASP_PROJECTS "/spot-erase-board/problem.pddl");

QString readAll(const QString& path) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) return {};
  return QString::fromUtf8(f.readAll());
}

// 0-based (line, index) of the nth occurrence of `needle`, or (-1, -1).
QPair<int, int> find(const PddlEditor& e, const QString& needle, int nth = 0) {
  for (int l = 0; l < e.lines(); ++l) {
    int from = 0;
    for (;;) {
      const int i = e.text(l).indexOf(needle, from);
      if (i < 0) break;
      if (nth-- == 0) return {l, i};
      from = i + 1;
    }
  }
  return {-1, -1};
}

QStringList errorsOf(const PddlEditor& e) {
  QStringList out;
  for (const EditorDiagnostic& d : e.diagnostics()) {
    if (d.severity == QLatin1String("error")) {
      out << QStringLiteral("%1:%2: %3").arg(d.line).arg(d.col).arg(d.message);
    }
  }
  return out;
}

long indicatorAt(const PddlEditor& e, int indicator, long pos) {
  return e.SendScintilla(QsciScintillaBase::SCI_INDICATORVALUEAT,
                         static_cast<unsigned long>(indicator), pos);
}

int styleAt(const PddlEditor& e, int line, int index) {
  return static_cast<int>(
      e.SendScintilla(QsciScintillaBase::SCI_GETSTYLEAT,
                      static_cast<unsigned long>(e.positionFromLineIndex(line, index))));
}

// Scintilla colours are 0xBBGGRR.
int luminance(long bgr) {
  return (299 * (bgr & 0xff) + 587 * ((bgr >> 8) & 0xff) + 114 * ((bgr >> 16) & 0xff)) / 1000;
}

}  // namespace

class PddlEditorTest : public QObject {
  Q_OBJECT

 private:
  QString domainText_;
  QString problemText_;

  // A problem editor checked against the Spot domain.
  void loadProblem(PddlEditor& e, const QString& text) {
    e.setRole(PddlEditor::Role::Problem);
    e.setFileName(kProblemPath);
    e.setDomainText(domainText_, kDomainPath);
    e.setText(text);
    e.checkNow();
  }

 private Q_SLOTS:
  void initTestCase() {
    domainText_ = readAll(kDomainPath);
    problemText_ = readAll(kProblemPath);
    QVERIFY(!domainText_.isEmpty());
    QVERIFY(!problemText_.isEmpty());
  }

  void domainLoadsWithoutDiagnostics() {
    PddlEditor e;
    QVERIFY(e.loadFile(kDomainPath));
    QCOMPARE(e.role(), PddlEditor::Role::Domain);
    QCOMPARE(e.text(), domainText_);
    QVERIFY2(e.diagnostics().isEmpty(), qPrintable(errorsOf(e).join('\n')));
    QVERIFY(!e.isModified());
    // Opening is not an edit: there is nothing to undo.
    QVERIFY(!e.isUndoAvailable());
  }

  void undefinedPredicateIsSquiggledAndFixed() {
    PddlEditor e;
    QVERIFY(e.loadFile(kDomainPath));
    QSignalSpy changed(&e, &PddlEditor::diagnosticsChanged);
    const auto [line, index] = find(e, QStringLiteral("(and (at ?c) (hand-empty)"));
    QVERIFY(line > 0);
    e.insertAt(QStringLiteral("(charged ?c) "), line, index + 5);
    QVERIFY(e.isModified());
    e.checkNow();
    QCOMPARE(changed.count(), 1);

    // 1-based, as printed: the name starts after `(and (`.
    const int wantLine = line + 1;
    const int wantCol = index + 7;
    const auto diags = e.diagnostics();
    QCOMPARE(diags.size(), 1);
    QCOMPARE(diags[0].severity, QStringLiteral("error"));
    QCOMPARE(diags[0].line, wantLine);
    QCOMPARE(diags[0].col, wantCol);
    QVERIFY2(diags[0].message.contains(QStringLiteral("undefined predicate `charged`")),
             qPrintable(diags[0].message));
    QCOMPARE(diags[0].file, kDomainPath);

    // The squiggle covers exactly the name `charged`.
    const long pos = e.positionFromLineIndex(line, index + 6);
    QVERIFY(indicatorAt(e, e.errorIndicator(), pos) > 0);
    QVERIFY(indicatorAt(e, e.errorIndicator(), pos + 6) > 0);
    QCOMPARE(indicatorAt(e, e.errorIndicator(), pos - 1), 0L);
    QCOMPARE(indicatorAt(e, e.errorIndicator(), pos + 7), 0L);
    QCOMPARE(indicatorAt(e, e.warningIndicator(), pos), 0L);
    QVERIFY(e.markersAtLine(line) & (1 << e.errorMarker()));
    QCOMPARE(e.markersAtLine(line - 1), 0U);
    // Hover text.
    QVERIFY(e.diagnosticAt(line, index + 8).contains(QStringLiteral("`charged`")));
    QVERIFY(e.diagnosticAt(line, 0).isEmpty());

    // The screenshot: highlighting and the squiggle, in the light theme.
    e.resize(1000, 640);
    e.show();
    QVERIFY(QTest::qWaitForWindowExposed(&e));
    e.goTo(wantLine, wantCol);
    QTest::qWait(50);
    QDir().mkpath(QStringLiteral(TASP_ARTIFACTS));
    QVERIFY(e.grab().save(QStringLiteral(TASP_ARTIFACTS "/pddl_editor.png")));

    // Hovering the squiggle shows the message.
    const int x =
        static_cast<int>(e.SendScintilla(QsciScintillaBase::SCI_POINTXFROMPOSITION, 0UL, pos + 2));
    const int y =
        static_cast<int>(e.SendScintilla(QsciScintillaBase::SCI_POINTYFROMPOSITION, 0UL, pos + 2));
    Q_EMIT e.SCN_DWELLSTART(static_cast<int>(pos + 2), x, y);
    QTRY_VERIFY_WITH_TIMEOUT(QToolTip::isVisible(), 5000);
    QVERIFY2(QToolTip::text().contains(QStringLiteral("undefined predicate `charged`")),
             qPrintable(QToolTip::text()));
    Q_EMIT e.SCN_DWELLEND(static_cast<int>(pos + 2), x, y);

    // Fix it: undo is QScintilla's own, back to the saved text.
    e.undo();
    QCOMPARE(e.text(), domainText_);
    QVERIFY(!e.isModified());
    e.checkNow();
    QVERIFY(e.diagnostics().isEmpty());
    QCOMPARE(changed.count(), 2);
    const long length = e.SendScintilla(QsciScintillaBase::SCI_GETLENGTH);
    for (long p = 0; p < length; ++p) QCOMPARE(indicatorAt(e, e.errorIndicator(), p), 0L);
    QCOMPARE(e.markersAtLine(line), 0U);
  }

  void checksAfterEditingWithoutBeingAsked() {
    PddlEditor e;
    QVERIFY(e.loadFile(kDomainPath));
    const auto [line, index] = find(e, QStringLiteral("(hand-empty)"), 1);
    QVERIFY(line > 0);
    e.insertAt(QStringLiteral("(hand-full) "), line, index);
    QVERIFY(e.diagnostics().isEmpty());  // not yet: debounced
    QTRY_VERIFY_WITH_TIMEOUT(!e.diagnostics().isEmpty(), 10000);
    QVERIFY(e.diagnostics()[0].message.contains(QStringLiteral("`hand-full`")));
  }

  void unbalancedParenthesisSaysWhereItOpened() {
    PddlEditor e;
    QVERIFY(e.loadFile(QStringLiteral(TASP_TEST_DATA "/bad/bad_unbalanced.pddl")));
    QStringList found;
    bool ok = false;
    for (const EditorDiagnostic& d : e.diagnostics()) {
      found << d.message;
      if (d.line == 7 && d.col == 19 && d.message.contains(QStringLiteral("opened at 7:19"))) {
        ok = true;
      }
    }
    QVERIFY2(ok, qPrintable(found.join('\n')));
    // A point diagnostic still gets a squiggle, on the `(` it names.
    QVERIFY(indicatorAt(e, e.errorIndicator(), e.positionFromLineIndex(6, 18)) > 0);
    QVERIFY(e.markersAtLine(6) & (1 << e.errorMarker()));
  }

  void problemIsCheckedAgainstItsDomain() {
    PddlEditor e;
    loadProblem(e, problemText_);
    QVERIFY2(e.diagnostics().isEmpty(), qPrintable(errorsOf(e).join('\n')));

    QString bad = problemText_;
    bad.replace(QStringLiteral("r1 r2 - room)"), QStringLiteral("r1 r2 - room x1 - robot)"));
    QVERIFY(bad != problemText_);
    e.setText(bad);
    e.checkNow();
    const auto [line, index] = find(e, QStringLiteral("- robot"));
    QVERIFY(line > 0);
    const QStringList errors = errorsOf(e);
    QVERIFY2(
        errors.contains(QStringLiteral("%1:%2: unknown type `robot`").arg(line + 1).arg(index + 3)),
        qPrintable(errors.join('\n')));
    QVERIFY(indicatorAt(e, e.errorIndicator(), e.positionFromLineIndex(line, index + 2)) > 0);
  }

  void problemWithoutDomainSaysSo() {
    PddlEditor e;
    e.setRole(PddlEditor::Role::Problem);
    e.setText(problemText_);
    e.checkNow();
    QCOMPARE(e.diagnostics().size(), 1);
    QCOMPARE(e.diagnostics()[0].severity, QStringLiteral("warning"));
    QVERIFY(e.diagnostics()[0].message.contains(QStringLiteral("no domain")));
    const auto [line, index] = find(e, QStringLiteral("spot-erase"));
    QVERIFY(indicatorAt(e, e.warningIndicator(), e.positionFromLineIndex(line, index)) > 0);
    QCOMPARE(indicatorAt(e, e.errorIndicator(), e.positionFromLineIndex(line, index)), 0L);
    QVERIFY(e.markersAtLine(line) & (1 << e.warningMarker()));
  }

  void completesPredicatesAfterParenInAction() {
    PddlEditor e;
    QVERIFY(e.loadFile(kDomainPath));
    const auto [line, index] = find(e, QStringLiteral("(and (at ?c) (hand-empty)"));
    e.insertAt(QStringLiteral("("), line, index + 5);
    const QStringList items = e.completionsAt(line, index + 6);
    for (const char* p : {"at", "robot-in", "in-room", "connects", "open", "opens-from",
                          "closes-from", "drawer-open", "in", "on", "holding", "hand-empty",
                          "erased", "blocks", "and", "not", "forall"}) {
      QVERIFY2(items.contains(QString::fromLatin1(p)), p);
    }
    QVERIFY(!items.contains(QStringLiteral("chest")));  // a type, not a predicate

    // Typing narrows the list.
    e.insertAt(QStringLiteral("dr"), line, index + 6);
    QCOMPARE(e.completionsAt(line, index + 8), QStringList{QStringLiteral("drawer-open")});
  }

  void completesVariablesSectionsAndTypes() {
    PddlEditor e;
    QVERIFY(e.loadFile(kDomainPath));
    // `?`: the variables of this action only.
    auto [line, index] = find(e, QStringLiteral("(and (at ?c) (hand-empty)"));
    e.insertAt(QStringLiteral("(at ?) "), line, index + 5);
    const QStringList vars = e.completionsAt(line, index + 10);
    QCOMPARE(vars, QStringList{QStringLiteral("?c")});

    // `(:` at section level.
    e.setText(domainText_);
    std::tie(line, index) = find(e, QStringLiteral("(:types"));
    e.insertAt(QStringLiteral("(:\n  "), line, index);
    const QStringList sections = e.completionsAt(line, index + 2);
    QVERIFY(sections.contains(QStringLiteral(":action")));
    QVERIFY(sections.contains(QStringLiteral(":predicates")));
    QVERIFY(!sections.contains(QStringLiteral(":init")));  // a problem's

    // After `-`: types.
    e.setText(domainText_);
    e.checkNow();
    std::tie(line, index) = find(e, QStringLiteral("(?c - chest)"));
    const QStringList types = e.completionsAt(line, index + 6);
    for (const char* t : {"chest", "place", "door", "eraser", "object"}) {
      QVERIFY2(types.contains(QString::fromLatin1(t)), t);
    }
    QVERIFY(!types.contains(QStringLiteral("at")));

    // Nothing inside comments.
    QVERIFY(e.completionsAt(0, 5).isEmpty());
  }

  void completesObjectsThatFitTheArgument() {
    PddlEditor e;
    loadProblem(e, problemText_);
    const auto [line, index] = find(e, QStringLiteral("(in e1 c1)"));
    e.insertAt(QStringLiteral(" (at "), line, index + 10);
    const QStringList items = e.completionsAt(line, index + 15);
    // `at` takes a place: the dock, chest, door, surface and board.
    QCOMPARE(items, (QStringList{"b1", "c1", "d1", "dock", "f1"}));
  }

  void completionPopupOpensOnTriggerAndCtrlSpace() {
    PddlEditor e;
    QVERIFY(e.loadFile(kDomainPath));
    e.show();
    QVERIFY(QTest::qWaitForWindowExposed(&e));
    e.setFocus();
    const auto [line, index] = find(e, QStringLiteral("(and (at ?c) (hand-empty)"));
    e.setCursorPosition(line, index + 5);
    QTest::keyClick(&e, '(');
    QCOMPARE(e.text(line).mid(index, 6), QStringLiteral("(and ("));
    QCOMPARE(e.SendScintilla(QsciScintillaBase::SCI_AUTOCACTIVE), 1L);
    QTest::keyClick(&e, Qt::Key_Escape);
    QCOMPARE(e.SendScintilla(QsciScintillaBase::SCI_AUTOCACTIVE), 0L);
    QTest::keyClick(&e, Qt::Key_Space, Qt::ControlModifier);
    QCOMPARE(e.SendScintilla(QsciScintillaBase::SCI_AUTOCACTIVE), 1L);
    // Choosing inserts the name.
    QTest::keyClicks(&e, QStringLiteral("drawer"));
    QTest::keyClick(&e, Qt::Key_Return);
    QVERIFY2(e.text(line).contains(QStringLiteral("(and (drawer-open(at ?c)")),
             qPrintable(e.text(line)));
  }

  void outlineListsDeclarationsWithLines() {
    PddlEditor e;
    QSignalSpy changed(&e, &PddlEditor::outlineChanged);
    QVERIFY(e.loadFile(kDomainPath));
    QCOMPARE(changed.count(), 1);
    QStringList actions;
    int predicates = 0;
    int types = 0;
    for (const OutlineItem& item : e.outline()) {
      if (item.kind == OutlineItem::Kind::Predicate) ++predicates;
      if (item.kind == OutlineItem::Kind::Type) ++types;
      if (item.kind != OutlineItem::Kind::Action) continue;
      actions << item.name;
      const auto [line, index] = find(e, QStringLiteral("(:action ") + item.name + '\n');
      QVERIFY2(line >= 0, qPrintable(item.name));
      QCOMPARE(item.line, line + 1);
      QCOMPARE(item.col, index + 10);
    }
    QCOMPARE(actions, (QStringList{"goto", "open-drawer", "open-door", "close-door", "pick",
                                   "place", "erase"}));
    QCOMPARE(predicates, 14);
    QCOMPARE(types, 9);

    PddlEditor p;
    loadProblem(p, problemText_);
    int objects = 0;
    int init = 0;
    int goal = 0;
    for (const OutlineItem& item : p.outline()) {
      if (item.kind == OutlineItem::Kind::Object) ++objects;
      if (item.kind == OutlineItem::Kind::Init) init = item.line;
      if (item.kind == OutlineItem::Kind::Goal) goal = item.line;
    }
    QCOMPARE(objects, 8);
    QCOMPARE(init, find(p, QStringLiteral("(:init")).first + 1);
    QCOMPARE(goal, find(p, QStringLiteral("(:goal")).first + 1);
  }

  void toggleCommentRoundTripsAndUndoes() {
    PddlEditor e;
    QVERIFY(e.loadFile(kDomainPath));
    // From the comment above `goto` (already commented) to its `:effect`.
    const int first = find(e, QStringLiteral("; Nobody can go")).first;
    const int last = find(e, QStringLiteral(":effect (and (not (at ?from))")).first;
    QVERIFY(first > 0 && last > first);
    // One undo step undoes the whole toggle, back to the saved state.
    e.setSelection(first, 0, last + 1, 0);
    e.toggleComment();
    QVERIFY(e.text() != domainText_);
    QVERIFY(e.isModified());
    e.undo();
    QCOMPARE(e.text(), domainText_);
    QVERIFY(!e.isModified());

    e.setSelection(first, 0, last + 1, 0);
    e.toggleComment();
    // Not all were comments: every line is commented at the common indent.
    for (int l = first; l <= last; ++l) {
      QVERIFY2(e.text(l).startsWith(QStringLiteral("  ; ")), qPrintable(e.text(l)));
    }
    QVERIFY(e.text(first).startsWith(QStringLiteral("  ; ; Nobody")));
    QVERIFY(!e.text(last + 1).contains(';'));  // the line the selection ends at
    int selFrom = -1;
    int selIndex = -1;
    int selTo = -1;
    int selToIndex = -1;
    e.getSelection(&selFrom, &selIndex, &selTo, &selToIndex);
    QCOMPARE(selFrom, first);  // still selected, for the second toggle
    QCOMPARE(selIndex, 0);
    QCOMPARE(selTo, last + 1);
    e.toggleComment();
    QCOMPARE(e.text(), domainText_);

    // Ctrl+/ on the caret's line.
    e.show();
    QVERIFY(QTest::qWaitForWindowExposed(&e));
    e.setFocus();
    const int drawer = find(e, QStringLiteral("(drawer-open ?c - place)")).first;
    e.setCursorPosition(drawer, 6);
    QTest::keyClick(&e, Qt::Key_Slash, Qt::ControlModifier);
    QVERIFY2(e.text(drawer).startsWith(QStringLiteral("    ; (drawer-open")),
             qPrintable(e.text(drawer)));
    QTest::keyClick(&e, Qt::Key_Slash, Qt::ControlModifier);
    QCOMPARE(e.text(), domainText_);
  }

  void goesToDefinitions() {
    PddlEditor e;
    QVERIFY(e.loadFile(kDomainPath));
    const auto decl = find(e, QStringLiteral("(drawer-open ?c - place)"));
    const auto use = find(e, QStringLiteral("(not (drawer-open ?c))"));
    QVERIFY(decl.first > 0 && use.first > decl.first);
    QSignalSpy elsewhere(&e, &PddlEditor::definitionRequested);

    QVERIFY(e.goToDefinition(use.first, use.second + 9));  // inside the name
    int line = -1;
    int index = -1;
    e.getCursorPosition(&line, &index);
    QCOMPARE(line, decl.first);
    QCOMPARE(index, decl.second + 1);

    // A type, and a variable bound by the action's parameters.
    const auto chestUse = find(e, QStringLiteral("(?c - chest)"));
    QVERIFY(e.goToDefinition(chestUse.first, chestUse.second + 7));
    e.getCursorPosition(&line, &index);
    QCOMPARE(line, find(e, QStringLiteral("door chest surface")).first);
    QCOMPARE(index, find(e, QStringLiteral("door chest surface")).second + 5);
    QVERIFY(e.goToDefinition(use.first, use.second + 19));  // `?c`
    e.getCursorPosition(&line, &index);
    QCOMPARE(line, chestUse.first);
    QCOMPARE(index, chestUse.second + 1);
    // A quantified variable goes to its quantifier.
    const auto forallX = find(e, QStringLiteral("(forall (?x - object)"));
    const auto useX = find(e, QStringLiteral("(blocks ?x ?to)"));
    QVERIFY(e.goToDefinition(useX.first, useX.second + 9));
    e.getCursorPosition(&line, &index);
    QCOMPARE(line, forallX.first);
    QCOMPARE(index, forallX.second + 9);
    // F12 at the caret.
    e.resize(1000, 640);  // big enough for the Ctrl+click below to land on text
    e.show();
    QVERIFY(QTest::qWaitForWindowExposed(&e));
    e.setFocus();
    e.setCursorPosition(use.first, use.second + 7);
    QTest::keyClick(&e, Qt::Key_F12);
    e.getCursorPosition(&line, &index);
    QCOMPARE(line, decl.first);

    // Ctrl+click on a use.
    e.setCursorPosition(use.first, 0);
    QTest::qWait(20);  // let the view scroll there before taking coordinates
    const long usePos = e.positionFromLineIndex(use.first, use.second + 8);
    const QPoint at(
        static_cast<int>(e.SendScintilla(QsciScintillaBase::SCI_POINTXFROMPOSITION, 0UL, usePos)) +
            2,
        static_cast<int>(e.SendScintilla(QsciScintillaBase::SCI_POINTYFROMPOSITION, 0UL, usePos)) +
            4);
    QTest::mouseClick(e.viewport(), Qt::LeftButton, Qt::ControlModifier, at);
    e.getCursorPosition(&line, &index);
    QCOMPARE(line, decl.first);
    QCOMPARE(index, decl.second + 1);

    QVERIFY(!e.goToDefinition(0, 3));  // a comment
    QCOMPARE(elsewhere.count(), 0);
  }

  void problemDefinitionsInTheDomainAreRequested() {
    PddlEditor p;
    loadProblem(p, problemText_);
    QSignalSpy elsewhere(&p, &PddlEditor::definitionRequested);
    const auto use = find(p, QStringLiteral("(in-room c1 r1)"));
    QVERIFY(p.goToDefinition(use.first, use.second + 2));
    QCOMPARE(elsewhere.count(), 1);
    PddlEditor d;
    d.setText(domainText_);
    const auto decl = find(d, QStringLiteral("(in-room ?p - place"));
    QCOMPARE(elsewhere[0][0].toString(), kDomainPath);
    QCOMPARE(elsewhere[0][1].toInt(), decl.first + 1);
    QCOMPARE(elsewhere[0][2].toInt(), decl.second + 2);

    // `dock` is an object here and a type in the domain: where it is
    // written decides.
    const auto objects = find(p, QStringLiteral("(:objects dock - dock"));
    const auto atDock = find(p, QStringLiteral("(at dock)"));
    QVERIFY(p.goToDefinition(atDock.first, atDock.second + 5));
    int line = -1;
    int index = -1;
    p.getCursorPosition(&line, &index);
    QCOMPARE(line, objects.first);
    QCOMPARE(index, objects.second + 10);
    QCOMPARE(elsewhere.count(), 1);
    QVERIFY(p.goToDefinition(objects.first, objects.second + 18));  // the type
    QCOMPARE(elsewhere.count(), 2);
    QCOMPARE(elsewhere[1][1].toInt(), find(d, QStringLiteral("door chest surface")).first + 1);
  }

  void highlightsByCategoryInBothThemes() {
    PddlEditor e;
    QVERIFY(e.loadFile(kDomainPath));
    e.SendScintilla(QsciScintillaBase::SCI_COLOURISE, 0UL, -1L);
    const auto act = find(e, QStringLiteral("(:action open-drawer"));
    const auto pre = find(e, QStringLiteral(":precondition (and (at ?c)"));
    const int comment = styleAt(e, 0, 2);
    const int paren = styleAt(e, act.first, act.second);
    const int keyword = styleAt(e, act.first, act.second + 2);
    const int name = styleAt(e, act.first, act.second + 10);
    const int builtin = styleAt(e, pre.first, pre.second + 15);
    const int variable = styleAt(e, pre.first, pre.second + 23);
    const QList<int> styles{comment, paren, keyword, name, builtin, variable};
    for (int i = 0; i < styles.size(); ++i) {
      for (int j = i + 1; j < styles.size(); ++j) QVERIFY(styles[i] != styles[j]);
    }
    QCOMPARE(styleAt(e, 1, 3), comment);
    QCOMPARE(styleAt(e, pre.first, pre.second + 1), keyword);  // `:precondition`
    QCOMPARE(styleAt(e, pre.first, pre.second + 24), variable);

    auto back = [&e](int style) {
      return e.SendScintilla(QsciScintillaBase::SCI_STYLEGETBACK,
                             static_cast<unsigned long>(style));
    };
    QVERIFY(luminance(back(name)) > 200);
    QVERIFY(luminance(back(QsciScintillaBase::STYLE_DEFAULT)) > 200);
    e.setDarkTheme(true);
    QVERIFY(e.isDarkTheme());
    QVERIFY(luminance(back(name)) < 60);
    QVERIFY(luminance(back(comment)) < 60);
    QVERIFY(luminance(back(QsciScintillaBase::STYLE_DEFAULT)) < 60);
    QVERIFY(luminance(e.SendScintilla(QsciScintillaBase::SCI_STYLEGETFORE,
                                      static_cast<unsigned long>(name))) > 150);
    e.resize(1000, 640);
    e.show();
    QVERIFY(QTest::qWaitForWindowExposed(&e));
    QVERIFY(e.grab().save(QStringLiteral(TASP_ARTIFACTS "/pddl_editor_dark.png")));
  }

  void goToClampsToTheText() {
    PddlEditor e;
    QVERIFY(e.loadFile(kDomainPath));
    int line = -1;
    int index = -1;
    e.goTo(9, 3);
    e.getCursorPosition(&line, &index);
    QCOMPARE(line, 8);
    QCOMPARE(index, 2);
    e.goTo(100000, 100000);
    e.getCursorPosition(&line, &index);
    QCOMPARE(line, e.lines() - 1);
    e.goTo(-4, -4);
    e.getCursorPosition(&line, &index);
    QCOMPARE(line, 0);
    QCOMPARE(index, 0);
  }

  void neverCrashes() {
    // Every broken file of the parser's suite, in both roles, with every
    // query at many positions; then random text and truncated domains.
    QStringList texts;
    const QDir bad(QStringLiteral(TASP_TEST_DATA "/bad"));
    for (const QString& f : bad.entryList({QStringLiteral("*.pddl")}, QDir::Files)) {
      texts << readAll(bad.filePath(f));
    }
    QVERIFY(texts.size() > 10);
    QRandomGenerator rng(20240611);
    const QString alphabet = QStringLiteral("()()?:;- \n\tabdefinor0123456789.=\x01\xe9");
    for (int i = 0; i < 60; ++i) {
      QString s;
      const int n = static_cast<int>(rng.bounded(400));
      for (int k = 0; k < n; ++k)
        s += alphabet[static_cast<int>(rng.bounded(static_cast<int>(alphabet.size())))];
      texts << s;
    }
    for (int cut = 0; cut < domainText_.size(); cut += 97) texts << domainText_.left(cut);

    for (const PddlEditor::Role role : {PddlEditor::Role::Domain, PddlEditor::Role::Problem}) {
      PddlEditor e;
      e.setRole(role);
      if (role == PddlEditor::Role::Problem) e.setDomainText(domainText_, kDomainPath);
      for (const QString& t : texts) {
        e.setText(t);
        e.checkNow();
        (void)e.outline();
        for (int probe = 0; probe < 12; ++probe) {
          const int l = static_cast<int>(rng.bounded(e.lines() + 2)) - 1;
          const int i = static_cast<int>(rng.bounded(90)) - 5;
          (void)e.completionsAt(l, i);
          (void)e.diagnosticAt(l, i);
          (void)e.goToDefinition(l, i);
          e.goTo(l, i);
        }
        e.selectAll();
        e.toggleComment();
      }
      QVERIFY(true);
    }
  }
};

QTEST_MAIN(PddlEditorTest)
#include "pddl_editor_test.moc"
