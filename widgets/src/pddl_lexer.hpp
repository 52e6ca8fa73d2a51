#pragma once
// widgets (private): PDDL tokens for the editor's highlighting, completion
// context and go-to-definition.
//
// This is deliberately not core/pddl's reader: highlighting must work on any
// fragment of a line while the user types (half a name, an unclosed list, a
// binary paste) and needs byte offsets of every token, comments included,
// which the AST does not keep. Token boundaries follow the core reader (a
// name is a run of printable ASCII other than `(`, `)` and `;`), so what is
// coloured as one name is what the parser reads as one name.

#include <QtGlobal>
// QScintilla's headers use Qt's `signals`/`slots` keywords: lend them to
// these includes when the includer builds with QT_NO_KEYWORDS.
#ifndef signals
#define signals Q_SIGNALS
#define slots Q_SLOTS
#define TASP_LENT_QT_KEYWORDS
#endif
#include <Qsci/qscilexercustom.h>
#include <Qsci/qsciscintilla.h>
#ifdef TASP_LENT_QT_KEYWORDS
#undef signals
#undef slots
#undef TASP_LENT_QT_KEYWORDS
#endif

#include <QColor>
#include <QStringList>
#include <string_view>
#include <vector>

namespace tasp::widgets::detail {

enum class TokenKind { Comment, Open, Close, Keyword, Variable, Builtin, Number, Dash, Name };

struct Token {
  TokenKind kind = TokenKind::Name;
  int begin = 0;  // byte offsets into the tokenized text, end one past the last byte
  int end = 0;
};

[[nodiscard]] bool isPddlNameChar(unsigned char c);
// Words coloured and completed as PDDL keywords (`and`, `forall`, ...).
[[nodiscard]] const QStringList& pddlBuiltinWords();
[[nodiscard]] bool isPddlBuiltin(std::string_view word);  // case-insensitive

// Every token of `text`; bytes between tokens are whitespace or characters
// PDDL does not allow (shown unstyled, the parser reports them).
[[nodiscard]] std::vector<Token> tokenizePddl(std::string_view text);

class PddlLexer : public QsciLexerCustom {
  Q_OBJECT

 public:
  enum Style { Default = 0, Comment, Keyword, Variable, Builtin, Paren, Number, Name, StyleCount };

  explicit PddlLexer(QObject* parent = nullptr);

  [[nodiscard]] const char* language() const override { return "PDDL"; }
  [[nodiscard]] QString description(int style) const override;
  void styleText(int start, int end) override;
  // Only parentheses styled as such match, so a `(` inside a comment does
  // not pair with real code.
  [[nodiscard]] int braceStyle() const override { return Paren; }
  // Double-click selects `open-drawer`, `?from` or `:precondition` whole.
  [[nodiscard]] const char* wordCharacters() const override;

  void setDark(bool dark);
  [[nodiscard]] bool isDark() const { return dark_; }

 private:
  bool dark_ = false;
};

}  // namespace tasp::widgets::detail
