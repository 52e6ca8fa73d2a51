#pragma once
// widgets: the studio's PDDL editor.
//
// A QScintilla editor that knows PDDL the way the VS Code PDDL extension and
// planning.domains do: highlighting, live diagnostics from core/pddl as
// squiggles (checked ~300 ms after the last edit), completion of the
// domain's names, an outline, `;` comment toggling and go to definition.
// The parsed AST is kept behind a pimpl so that including this header does
// not pull core/pddl into every studio file.
//
// Positions: `line`/`index` arguments follow QScintilla (0-based line,
// character index in the line); `goTo` and EditorDiagnostic use the 1-based
// `line:col` that diagnostics print (col counts bytes, like core/pddl).

#include <QtGlobal>
// QScintilla's headers use Qt's `signals`/`slots` keywords: lend them to
// these includes when the includer builds with QT_NO_KEYWORDS.
#ifndef signals
#define signals Q_SIGNALS
#define slots Q_SLOTS
#define TASP_LENT_QT_KEYWORDS
#endif
#include <Qsci/qsciscintilla.h>
#ifdef TASP_LENT_QT_KEYWORDS
#undef signals
#undef slots
#undef TASP_LENT_QT_KEYWORDS
#endif

#include <QString>
#include <QStringList>
#include <QTimer>
#include <QVector>
#include <memory>

namespace tasp::widgets {

namespace detail {
class PddlLexer;
}

struct EditorDiagnostic {
  int line = 0;  // 1-based, as printed; 0 when the position is unknown
  int col = 0;   // 1-based byte column, as printed
  int endLine = 0;
  int endCol = 0;    // one past the last character
  QString severity;  // "error", "warning" or "note"
  QString message;
  QString file;
  friend bool operator==(const EditorDiagnostic&, const EditorDiagnostic&) = default;
};

struct OutlineItem {
  enum class Kind { Type, Predicate, Function, Object, Action, Init, Goal };
  Kind kind = Kind::Action;
  QString name;
  int line = 0;  // 1-based
  int col = 0;   // 1-based
  friend bool operator==(const OutlineItem&, const OutlineItem&) = default;
};

class PddlEditor : public QsciScintilla {
  Q_OBJECT

 public:
  enum class Role { Domain, Problem };

  explicit PddlEditor(QWidget* parent = nullptr);
  ~PddlEditor() override;

  void setRole(Role role);
  [[nodiscard]] Role role() const { return role_; }
  // "(define (problem" decides; anything else is taken as a domain.
  [[nodiscard]] static Role guessRole(const QString& text);

  // The name diagnostics carry and the file `saveFile()` writes by default.
  void setFileName(const QString& fileName);
  [[nodiscard]] QString fileName() const { return fileName_; }
  // Reads the file, guesses its role, resets undo history and the modified
  // flag, and checks it at once. On failure leaves the editor unchanged.
  bool loadFile(const QString& path, QString* error = nullptr);
  // Empty `path`: fileName(). Clears the modified flag on success.
  bool saveFile(const QString& path = {}, QString* error = nullptr);

  // A problem is checked against this domain (the core checker needs both).
  // Without one only the problem's syntax is checked, and a warning says so.
  void setDomainText(const QString& text, const QString& fileName);

  void setDarkTheme(bool dark);
  [[nodiscard]] bool isDarkTheme() const { return dark_; }

  // The last check's diagnostics in reported order; each names its file and
  // only this file's are drawn.
  [[nodiscard]] QVector<EditorDiagnostic> diagnostics() const { return diagnostics_; }
  // Parses and checks now instead of waiting for the debounce timer.
  void checkNow();
  // The messages shown when hovering (line, index); empty when none.
  [[nodiscard]] QString diagnosticAt(int line, int index) const;
  // Indicator numbers of the squiggles and marker numbers of the margin
  // symbols, for SCI_INDICATORVALUEAT / markersAtLine().
  [[nodiscard]] int errorIndicator() const { return errorIndicator_; }
  [[nodiscard]] int warningIndicator() const { return warningIndicator_; }
  [[nodiscard]] int errorMarker() const { return errorMarker_; }
  [[nodiscard]] int warningMarker() const { return warningMarker_; }

  // What the completion list offers with the caret at (line, index), already
  // filtered by the partial word before it: after `(` predicates and
  // keywords, after `?` the variables in scope, after `:` the sections,
  // requirements or action keys that fit, after `-` types, in argument
  // position the objects whose type fits; otherwise everything.
  [[nodiscard]] QStringList completionsAt(int line, int index) const;
  // Shows completionsAt() at the caret (Ctrl+Space, or after `(`, `?`, `:`).
  void showCompletions();

  [[nodiscard]] QVector<OutlineItem> outline() const { return outline_; }

  // Ctrl+/: comments the selected lines with `; ` at their common
  // indentation, or uncomments them when all already are; one undo step.
  void toggleComment();
  // F12 / Ctrl+click: jumps to the declaration of the name at (line, index).
  // A declaration in another file (a problem's predicate lives in the domain)
  // emits definitionRequested() instead. False when nothing is declared.
  bool goToDefinition(int line, int index);
  // 1-based line:col as in diagnostics; out-of-range values are clamped.
  void goTo(int line, int col);

 Q_SIGNALS:
  void diagnosticsChanged();
  void outlineChanged();
  void definitionRequested(const QString& file, int line, int col);

 protected:
  void keyPressEvent(QKeyEvent* event) override;
  bool event(QEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;

 private:
  struct Model;

  [[nodiscard]] long bytePosition(int line, int col) const;
  [[nodiscard]] QString parserFileName() const;
  void applyTheme();
  void showDiagnostics();
  void rebuildOutline();
  void onCharAdded(int ch);
  void onDwellStart(int position, int x, int y);

  std::unique_ptr<Model> model_;
  detail::PddlLexer* lexer_ = nullptr;
  QTimer checkTimer_;
  Role role_ = Role::Domain;
  QString fileName_;
  bool dark_ = false;
  int errorIndicator_ = -1;
  int warningIndicator_ = -1;
  int errorMarker_ = -1;
  int warningMarker_ = -1;
  QVector<EditorDiagnostic> diagnostics_;
  QVector<OutlineItem> outline_;
};

}  // namespace tasp::widgets
