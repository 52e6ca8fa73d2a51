#pragma once
// Find and Replace for the studio's text editors (QScintilla): a bar under
// the editor tabs, Ctrl+F showing the find row and Ctrl+H the replace row
// too, F3 / Shift+F3 for the next / previous match, Escape hiding it. It
// searches whichever editor is current (setEditor), with QScintilla's own
// search (findFirst/findNext/replace); Replace All is one undo step.
#include <QWidget>

class QCheckBox;
class QLabel;
class QLineEdit;
class QsciScintilla;
class QToolButton;

namespace tasp::widgets {

class FindReplaceBar : public QWidget {
  Q_OBJECT
 public:
  explicit FindReplaceBar(QWidget* parent = nullptr);

  // The editor searched (null: none, the bar's actions do nothing).
  void setEditor(QsciScintilla* editor);
  [[nodiscard]] QsciScintilla* editor() const { return editor_; }

  // The find row, focused, the editor's selection (one line) as the text.
  void showFind();
  // The find and replace rows.
  void showReplace();

  // Select the next (previous) match from the cursor, wrapping round; false
  // when there is none.
  bool findNext();
  bool findPrevious();
  // Replaces the selected match and selects the next; false when the
  // selection is not a match (then it finds the next one first).
  bool replaceOne();
  // Replaces every match in the editor as one undo step; how many.
  int replaceAll();

  [[nodiscard]] QLineEdit* findField() const { return find_; }
  [[nodiscard]] QLineEdit* replaceField() const { return replace_; }
  void setCaseSensitive(bool on);
  void setWholeWords(bool on);
  void setRegularExpression(bool on);

 protected:
  void keyPressEvent(QKeyEvent* event) override;

 private:
  bool search(bool forward, bool fromSelectionStart);
  void setReplaceShown(bool on);
  void report(const QString& text);

  QsciScintilla* editor_ = nullptr;
  QLineEdit* find_ = nullptr;
  QLineEdit* replace_ = nullptr;
  QCheckBox* case_ = nullptr;
  QCheckBox* words_ = nullptr;
  QCheckBox* regex_ = nullptr;
  QWidget* replaceRow_ = nullptr;
  QLabel* status_ = nullptr;
};

}  // namespace tasp::widgets
