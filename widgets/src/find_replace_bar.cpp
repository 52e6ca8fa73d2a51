// See find_replace_bar.hpp.
#include "tasp/widgets/find_replace_bar.hpp"

#include <Qsci/qsciscintilla.h>

#include <QCheckBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QToolButton>

namespace tasp::widgets {

FindReplaceBar::FindReplaceBar(QWidget* parent) : QWidget(parent) {
  setObjectName("findReplaceBar");
  auto* grid = new QGridLayout(this);
  grid->setContentsMargins(4, 2, 4, 2);
  find_ = new QLineEdit(this);
  find_->setObjectName("findText");
  find_->setPlaceholderText(tr("Find"));
  find_->setClearButtonEnabled(true);
  auto* next = new QPushButton(tr("Next"), this);
  auto* previous = new QPushButton(tr("Previous"), this);
  case_ = new QCheckBox(tr("Aa"), this);
  case_->setToolTip(tr("Match case"));
  words_ = new QCheckBox(tr("Word"), this);
  words_->setToolTip(tr("Whole words only"));
  regex_ = new QCheckBox(tr(".*"), this);
  regex_->setToolTip(tr("Regular expression"));
  auto* close = new QToolButton(this);
  close->setText(QStringLiteral("×"));
  close->setToolTip(tr("Close (Escape)"));
  status_ = new QLabel(this);
  grid->addWidget(find_, 0, 0);
  grid->addWidget(previous, 0, 1);
  grid->addWidget(next, 0, 2);
  grid->addWidget(case_, 0, 3);
  grid->addWidget(words_, 0, 4);
  grid->addWidget(regex_, 0, 5);
  grid->addWidget(status_, 0, 6);
  grid->addWidget(close, 0, 7);
  grid->setColumnStretch(0, 1);

  replaceRow_ = new QWidget(this);
  auto* row = new QHBoxLayout(replaceRow_);
  row->setContentsMargins(0, 0, 0, 0);
  replace_ = new QLineEdit(replaceRow_);
  replace_->setObjectName("replaceText");
  replace_->setPlaceholderText(tr("Replace with"));
  auto* one = new QPushButton(tr("Replace"), replaceRow_);
  auto* all = new QPushButton(tr("Replace All"), replaceRow_);
  row->addWidget(replace_, 1);
  row->addWidget(one);
  row->addWidget(all);
  grid->addWidget(replaceRow_, 1, 0, 1, 8);

  connect(find_, &QLineEdit::returnPressed, this, [this] { findNext(); });
  connect(replace_, &QLineEdit::returnPressed, this, [this] { replaceOne(); });
  connect(next, &QPushButton::clicked, this, [this] { findNext(); });
  connect(previous, &QPushButton::clicked, this, [this] { findPrevious(); });
  connect(one, &QPushButton::clicked, this, [this] { replaceOne(); });
  connect(all, &QPushButton::clicked, this, [this] { replaceAll(); });
  connect(close, &QToolButton::clicked, this, &QWidget::hide);
  replaceRow_->hide();
  hide();
}

void FindReplaceBar::setEditor(QsciScintilla* editor) {
  editor_ = editor;
  status_->clear();
}

void FindReplaceBar::setCaseSensitive(bool on) { case_->setChecked(on); }
void FindReplaceBar::setWholeWords(bool on) { words_->setChecked(on); }
void FindReplaceBar::setRegularExpression(bool on) { regex_->setChecked(on); }

void FindReplaceBar::showFind() {
  if (editor_ && editor_->hasSelectedText() && !editor_->selectedText().contains('\n'))
    find_->setText(editor_->selectedText());
  show();
  find_->setFocus();
  find_->selectAll();
}

void FindReplaceBar::showReplace() {
  showFind();
  setReplaceShown(true);
}

void FindReplaceBar::setReplaceShown(bool on) { replaceRow_->setVisible(on); }

void FindReplaceBar::report(const QString& text) { status_->setText(text); }

bool FindReplaceBar::search(bool forward, bool fromSelectionStart) {
  if (!editor_ || find_->text().isEmpty()) return false;
  int line = -1, index = -1;
  if (editor_->hasSelectedText()) {
    int l0, i0, l1, i1;
    editor_->getSelection(&l0, &i0, &l1, &i1);
    // Backwards, QScintilla searches before the position given; forwards,
    // from it: start at the selection's start or end so the current match
    // is found again (Replace) or skipped (Next/Previous).
    if (forward) {
      line = fromSelectionStart ? l0 : l1;
      index = fromSelectionStart ? i0 : i1;
    } else {
      line = l0;
      index = i0;
    }
  }
  const bool found =
      editor_->findFirst(find_->text(), regex_->isChecked(), case_->isChecked(),
                         words_->isChecked(), /*wrap=*/true, forward, line, index, /*show=*/true,
                         /*posix=*/false, /*cxx11=*/true);
  report(found ? QString() : tr("Not found"));
  return found;
}

bool FindReplaceBar::findNext() { return search(true, false); }
bool FindReplaceBar::findPrevious() { return search(false, false); }

bool FindReplaceBar::replaceOne() {
  if (!editor_ || editor_->isReadOnly()) return false;
  // The selection is a match when a search from its start selects it again.
  int l0 = 0, i0 = 0, l1 = 0, i1 = 0;
  const bool hadSelection = editor_->hasSelectedText();
  if (hadSelection) editor_->getSelection(&l0, &i0, &l1, &i1);
  if (!search(true, true)) return false;
  int m0, j0, m1, j1;
  editor_->getSelection(&m0, &j0, &m1, &j1);
  if (!hadSelection || m0 != l0 || j0 != i0 || m1 != l1 || j1 != i1) return false;
  editor_->replace(replace_->text());
  search(true, false);
  return true;
}

int FindReplaceBar::replaceAll() {
  if (!editor_ || editor_->isReadOnly() || find_->text().isEmpty()) return 0;
  int count = 0;
  // From the top, without wrapping, each match replaced once: a
  // replacement that contains the text is never searched again. An empty
  // match (a regular expression such as "x*") ends the loop.
  const int limit = editor_->length() + 1;
  editor_->beginUndoAction();
  bool found = editor_->findFirst(find_->text(), regex_->isChecked(), case_->isChecked(),
                                  words_->isChecked(), /*wrap=*/false, /*forward=*/true, 0, 0,
                                  /*show=*/false, false, true);
  while (found && count < limit && editor_->hasSelectedText()) {
    editor_->replace(replace_->text());
    ++count;
    found = editor_->findNext();
  }
  editor_->endUndoAction();
  report(tr("%n replaced", nullptr, count));
  return count;
}

void FindReplaceBar::keyPressEvent(QKeyEvent* event) {
  if (event->key() == Qt::Key_Escape) {
    hide();
    if (editor_) editor_->setFocus();
    return;
  }
  QWidget::keyPressEvent(event);
}

}  // namespace tasp::widgets
