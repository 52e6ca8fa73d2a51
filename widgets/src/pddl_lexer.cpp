#include "pddl_lexer.hpp"

#include <QByteArray>
#include <QFont>
#include <QFontDatabase>
#include <algorithm>
#include <array>
#include <cctype>

namespace tasp::widgets::detail {

namespace {

bool isNumber(std::string_view w) {
  std::size_t i = 0;
  if (i < w.size() && (w[i] == '-' || w[i] == '+')) ++i;
  bool digits = false;
  bool dot = false;
  for (; i < w.size(); ++i) {
    const auto c = static_cast<unsigned char>(w[i]);
    if (std::isdigit(c)) {
      digits = true;
    } else if (c == '.' && !dot) {
      dot = true;
    } else {
      return false;
    }
  }
  return digits;
}

// Scintilla's message interface takes untyped integers; one cast here keeps
// the call sites readable under -Wold-style-cast.
long sci(QsciScintilla* e, unsigned int msg, long w = 0, long l = 0) {
  return e->SendScintilla(msg, static_cast<unsigned long>(w), l);
}

struct Palette {
  QColor paper, text, comment, keyword, variable, builtin, paren, number, name;
};

// VS Code's Light+ and Dark+ colours, which users of the PDDL extension
// already read fluently.
const Palette kLight{QColor(0xff, 0xff, 0xff), QColor(0x1f, 0x1f, 0x1f), QColor(0x00, 0x80, 0x00),
                     QColor(0x00, 0x00, 0xff), QColor(0x00, 0x70, 0xc1), QColor(0xaf, 0x00, 0xdb),
                     QColor(0x61, 0x61, 0x61), QColor(0x09, 0x86, 0x58), QColor(0x26, 0x26, 0x26)};
const Palette kDark{QColor(0x1e, 0x1e, 0x1e), QColor(0xd4, 0xd4, 0xd4), QColor(0x6a, 0x99, 0x55),
                    QColor(0x56, 0x9c, 0xd6), QColor(0x9c, 0xdc, 0xfe), QColor(0xc5, 0x86, 0xc0),
                    QColor(0xa0, 0xa0, 0xa0), QColor(0xb5, 0xce, 0xa8), QColor(0xdc, 0xdc, 0xaa)};

}  // namespace

bool isPddlNameChar(unsigned char c) {
  return c > 0x20 && c < 0x7f && c != '(' && c != ')' && c != ';';
}

const QStringList& pddlBuiltinWords() {
  static const QStringList words{"define", "domain",   "problem",  "and",      "or",
                                 "not",    "forall",   "exists",   "when",     "either",
                                 "imply",  "increase", "decrease", "minimize", "maximize"};
  return words;
}

bool isPddlBuiltin(std::string_view word) {
  if (word.empty() || word.size() > 16) return false;
  std::string lower(word);
  for (auto& ch : lower) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  const QString w = QString::fromLatin1(lower.data(), static_cast<qsizetype>(lower.size()));
  return pddlBuiltinWords().contains(w);
}

std::vector<Token> tokenizePddl(std::string_view text) {
  std::vector<Token> out;
  const int n = static_cast<int>(text.size());
  int i = 0;
  while (i < n) {
    const auto c = static_cast<unsigned char>(text[static_cast<std::size_t>(i)]);
    if (c == ';') {
      int j = i;
      while (j < n && text[static_cast<std::size_t>(j)] != '\n' &&
             text[static_cast<std::size_t>(j)] != '\r') {
        ++j;
      }
      out.push_back({TokenKind::Comment, i, j});
      i = j;
    } else if (c == '(' || c == ')') {
      out.push_back({c == '(' ? TokenKind::Open : TokenKind::Close, i, i + 1});
      ++i;
    } else if (isPddlNameChar(c)) {
      int j = i;
      while (j < n &&
             isPddlNameChar(static_cast<unsigned char>(text[static_cast<std::size_t>(j)]))) {
        ++j;
      }
      const std::string_view w =
          text.substr(static_cast<std::size_t>(i), static_cast<std::size_t>(j - i));
      TokenKind kind = TokenKind::Name;
      if (w == "-") {
        kind = TokenKind::Dash;
      } else if (w[0] == ':') {
        kind = TokenKind::Keyword;
      } else if (w[0] == '?') {
        kind = TokenKind::Variable;
      } else if (isNumber(w)) {
        kind = TokenKind::Number;
      } else if (isPddlBuiltin(w)) {
        kind = TokenKind::Builtin;
      }
      out.push_back({kind, i, j});
      i = j;
    } else {
      ++i;  // whitespace, or a byte the parser rejects: left unstyled
    }
  }
  return out;
}

PddlLexer::PddlLexer(QObject* parent) : QsciLexerCustom(parent) {
  QFont mono = QFontDatabase::systemFont(QFontDatabase::FixedFont);
  mono.setPointSize(10);
  setDefaultFont(mono);
  setFont(mono, -1);
  QFont italic = mono;
  italic.setItalic(true);
  setFont(italic, Comment);
  QFont bold = mono;
  bold.setBold(true);
  setFont(bold, Builtin);
  setDark(false);
}

QString PddlLexer::description(int style) const {
  switch (style) {
    case Default: return QStringLiteral("Default");
    case Comment: return QStringLiteral("Comment");
    case Keyword: return QStringLiteral("Section keyword or requirement");
    case Variable: return QStringLiteral("Variable");
    case Builtin: return QStringLiteral("PDDL keyword");
    case Paren: return QStringLiteral("Parenthesis");
    case Number: return QStringLiteral("Number");
    case Name: return QStringLiteral("Name");
    default: return {};
  }
}

const char* PddlLexer::wordCharacters() const {
  return "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789-_?:";
}

void PddlLexer::setDark(bool dark) {
  dark_ = dark;
  const Palette& p = dark ? kDark : kLight;
  setDefaultPaper(p.paper);
  setDefaultColor(p.text);
  setPaper(p.paper, -1);
  const std::array<std::pair<Style, QColor>, StyleCount> colours{{{Default, p.text},
                                                                  {Comment, p.comment},
                                                                  {Keyword, p.keyword},
                                                                  {Variable, p.variable},
                                                                  {Builtin, p.builtin},
                                                                  {Paren, p.paren},
                                                                  {Number, p.number},
                                                                  {Name, p.name}}};
  for (const auto& [style, colour] : colours) setColor(colour, style);
}

void PddlLexer::styleText(int start, int end) {
  QsciScintilla* e = editor();
  if (!e || end <= start) return;
  // Every token ends on its line, so restyling whole lines is always
  // correct; Scintilla may ask for a range that splits a name.
  const long length = sci(e, QsciScintillaBase::SCI_GETLENGTH);
  const long firstLine = sci(e, QsciScintillaBase::SCI_LINEFROMPOSITION, start);
  const long lastLine = sci(e, QsciScintillaBase::SCI_LINEFROMPOSITION, std::max(start, end - 1));
  const long from = sci(e, QsciScintillaBase::SCI_POSITIONFROMLINE, firstLine);
  const long to = lastLine + 1 < sci(e, QsciScintillaBase::SCI_GETLINECOUNT)
                      ? sci(e, QsciScintillaBase::SCI_POSITIONFROMLINE, lastLine + 1)
                      : length;
  if (to <= from) return;
  QByteArray bytes(static_cast<qsizetype>(to - from + 1), '\0');
  e->SendScintilla(QsciScintillaBase::SCI_GETTEXTRANGE, from, to, bytes.data());
  bytes.resize(static_cast<qsizetype>(to - from));

  const auto tokens =
      tokenizePddl(std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())));
  startStyling(static_cast<int>(from));
  int at = 0;
  for (const Token& t : tokens) {
    if (t.begin > at) setStyling(t.begin - at, Default);
    Style s = Name;
    switch (t.kind) {
      case TokenKind::Comment: s = Comment; break;
      case TokenKind::Open:
      case TokenKind::Close:
      case TokenKind::Dash: s = Paren; break;
      case TokenKind::Keyword: s = Keyword; break;
      case TokenKind::Variable: s = Variable; break;
      case TokenKind::Builtin: s = Builtin; break;
      case TokenKind::Number: s = Number; break;
      case TokenKind::Name: s = Name; break;
    }
    setStyling(t.end - t.begin, s);
    at = t.end;
  }
  if (bytes.size() > at) setStyling(static_cast<int>(bytes.size()) - at, Default);
}

}  // namespace tasp::widgets::detail
