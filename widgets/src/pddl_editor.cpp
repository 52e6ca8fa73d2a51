#include "tasp/widgets/pddl_editor.hpp"

#include <QFile>
#include <QFontDatabase>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QRegularExpression>
#include <QSaveFile>
#include <QToolTip>
#include <algorithm>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "pddl_lexer.hpp"
#include "tasp/pddl/ast.hpp"
#include "tasp/pddl/checker.hpp"
#include "tasp/pddl/model.hpp"
#include "tasp/pddl/parser.hpp"

namespace tasp::widgets {

using detail::Token;
using detail::TokenKind;

// The ASTs of the last successful parse. They are kept when a later parse
// fails outright, so completion and the outline keep working while the text
// is half-typed.
struct PddlEditor::Model {
  std::optional<pddl::Domain> ownDomain;    // Role::Domain: this text
  std::optional<pddl::Problem> problem;     // Role::Problem: this text
  std::optional<pddl::Domain> givenDomain;  // Role::Problem: setDomainText()
  QString givenFile;
  std::size_t givenErrors = 0;
  bool givenSet = false;
};

namespace {

constexpr int kDebounceMs = 300;
constexpr int kDwellMs = 400;

const QStringList kDomainSections{":requirements", ":types",     ":constants",
                                  ":predicates",   ":functions", ":action"};
const QStringList kProblemSections{":domain", ":requirements", ":objects",
                                   ":init",   ":goal",         ":metric"};
const QStringList kActionKeys{":parameters", ":precondition", ":effect"};
// What core/pddl's parser accepts; offering more would invite errors.
QStringList requirementWords() {
  QStringList out;
  for (const std::string& r : pddl::supportedRequirements()) out << QString::fromStdString(r);
  return out;
}
const QStringList kRequirements = requirementWords();
const QStringList kFormulaWords{"and",    "or",   "not",      "imply", "forall",
                                "exists", "when", "increase", "="};

QString qs(const std::string& s) {
  return QString::fromUtf8(s.data(), static_cast<qsizetype>(s.size()));
}

QString lowerText(std::string_view s) {
  return QString::fromUtf8(s.data(), static_cast<qsizetype>(s.size())).toLower();
}

// What surrounds a byte position: the lists it is inside and the partial
// name before it. Computed from tokens, not the AST, because it must work on
// text that does not parse.
struct Context {
  std::vector<Token> tokens;
  std::vector<int> open;  // token indices of the unclosed `(` before the word, outermost first
  int wordBegin = 0;      // the partial name ending at the position
  QString word;
  bool inComment = false;
  bool head = false;       // the word is the first element of its list
  bool afterDash = false;  // `?x - |`: a type goes here
  int argIndex = -1;       // 0-based argument position in the innermost list (-1: head)
  QString actionKey;       // the last `:parameters`/`:precondition`/`:effect` seen in the section
  std::string_view text;

  [[nodiscard]] QString tokenText(int i) const {
    const Token& t = tokens[static_cast<std::size_t>(i)];
    return lowerText(
        text.substr(static_cast<std::size_t>(t.begin), static_cast<std::size_t>(t.end - t.begin)));
  }
  // Lower-cased first element of the k-th enclosing list, when it is a name.
  [[nodiscard]] QString headOf(std::size_t k) const {
    if (k >= open.size()) return {};
    for (auto i = static_cast<std::size_t>(open[k]) + 1; i < tokens.size(); ++i) {
      const Token& t = tokens[i];
      if (t.begin >= wordBegin) return {};
      if (t.kind == TokenKind::Comment) continue;
      if (t.kind == TokenKind::Open || t.kind == TokenKind::Close) return {};
      return tokenText(static_cast<int>(i));
    }
    return {};
  }
  [[nodiscard]] QString section() const { return headOf(1); }
  // Index one past the `)` closing the list opened at token `openIdx`.
  [[nodiscard]] std::size_t listEnd(int openIdx) const {
    int depth = 0;
    for (auto i = static_cast<std::size_t>(openIdx); i < tokens.size(); ++i) {
      if (tokens[i].kind == TokenKind::Open) ++depth;
      if (tokens[i].kind == TokenKind::Close && --depth == 0) return i + 1;
    }
    return tokens.size();
  }
};

Context analyse(std::string_view text, int pos) {
  Context c;
  c.text = text;
  pos = std::clamp(pos, 0, static_cast<int>(text.size()));
  int b = pos;
  while (b > 0 && detail::isPddlNameChar(
                      static_cast<unsigned char>(text[static_cast<std::size_t>(b - 1)]))) {
    --b;
  }
  c.wordBegin = b;
  c.word = lowerText(text.substr(static_cast<std::size_t>(b), static_cast<std::size_t>(pos - b)));
  c.tokens = detail::tokenizePddl(text);

  struct Level {
    int token;
    int elements;
  };
  std::vector<Level> levels;
  int prev = -1;
  for (std::size_t i = 0; i < c.tokens.size(); ++i) {
    const Token& t = c.tokens[i];
    if (t.kind == TokenKind::Comment) {
      if (t.begin < pos && pos <= t.end) c.inComment = true;
      if (t.begin >= b) break;
      continue;
    }
    if (t.end > b) break;
    prev = static_cast<int>(i);
    if (t.kind == TokenKind::Open) {
      if (!levels.empty()) ++levels.back().elements;
      // A new section forgets the previous action's keys.
      if (levels.size() == 1) c.actionKey.clear();
      levels.push_back({static_cast<int>(i), 0});
    } else if (t.kind == TokenKind::Close) {
      if (!levels.empty()) levels.pop_back();
    } else {
      if (!levels.empty()) ++levels.back().elements;
      if (levels.size() == 2 && t.kind == TokenKind::Keyword) {
        c.actionKey = c.tokenText(static_cast<int>(i));
      }
    }
  }
  for (const Level& l : levels) c.open.push_back(l.token);
  if (prev >= 0) {
    const Token& p = c.tokens[static_cast<std::size_t>(prev)];
    c.head = p.kind == TokenKind::Open;
    c.afterDash = p.kind == TokenKind::Dash;
  }
  if (!levels.empty()) c.argIndex = levels.back().elements - 1;
  return c;
}

void addNames(QStringList& out, const std::vector<pddl::TypedName>& names) {
  for (const auto& n : names) out << qs(n.name.text);
}

}  // namespace

PddlEditor::PddlEditor(QWidget* parent) : QsciScintilla(parent), model_(std::make_unique<Model>()) {
  setUtf8(true);
  lexer_ = new detail::PddlLexer(this);
  setLexer(lexer_);

  // Line numbers in margin 0, diagnostic symbols in margin 1.
  QFont mono = QFontDatabase::systemFont(QFontDatabase::FixedFont);
  mono.setPointSize(10);
  setMarginsFont(mono);
  setMarginType(0, NumberMargin);
  setMarginLineNumbers(0, true);
  setMarginWidth(0, QStringLiteral("00000"));
  setMarginType(1, SymbolMargin);
  setMarginWidth(1, 16);
  setMarginWidth(2, 0);
  setFolding(NoFoldStyle);

  setBraceMatching(SloppyBraceMatch);
  setCaretLineVisible(true);
  setAutoIndent(true);
  setIndentationsUseTabs(false);
  setIndentationWidth(2);
  setTabWidth(2);
  setEolMode(EolUnix);
  // The horizontal scroll bar follows the longest line instead of
  // Scintilla's fixed 2000 pixels.
  SendScintilla(SCI_SETSCROLLWIDTH, 1UL);
  SendScintilla(SCI_SETSCROLLWIDTHTRACKING, 1UL);
  // Completion is driven from here (completionsAt), not by QScintilla's
  // word lists.
  setAutoCompletionSource(AcsNone);

  // Markers: the warning first so that an error, defined later, is drawn on
  // top of it on a line that has both.
  warningMarker_ = markerDefine(Circle);
  errorMarker_ = markerDefine(Circle);
  setMarginMarkerMask(0, 0);
  setMarginMarkerMask(1, (1 << warningMarker_) | (1 << errorMarker_));
  warningIndicator_ = indicatorDefine(SquiggleIndicator);
  errorIndicator_ = indicatorDefine(SquiggleIndicator);

  SendScintilla(SCI_SETMOUSEDWELLTIME, static_cast<unsigned long>(kDwellMs));
  connect(this, &QsciScintillaBase::SCN_DWELLSTART, this, &PddlEditor::onDwellStart);
  connect(this, &QsciScintillaBase::SCN_DWELLEND, this, [] { QToolTip::hideText(); });
  connect(this, &QsciScintillaBase::SCN_CHARADDED, this, &PddlEditor::onCharAdded);

  checkTimer_.setSingleShot(true);
  checkTimer_.setInterval(kDebounceMs);
  connect(&checkTimer_, &QTimer::timeout, this, &PddlEditor::checkNow);
  connect(this, &QsciScintilla::textChanged, this, [this] { checkTimer_.start(); });

  applyTheme();
}

PddlEditor::~PddlEditor() = default;

PddlEditor::Role PddlEditor::guessRole(const QString& text) {
  // Comments may precede `(define`; strip them before looking.
  QString code;
  for (const QString& line : text.left(20000).split(QLatin1Char('\n'))) {
    code += line.section(QLatin1Char(';'), 0, 0) + QLatin1Char(' ');
  }
  static const QRegularExpression problem(QStringLiteral("\\(\\s*define\\s*\\(\\s*problem\\b"),
                                          QRegularExpression::CaseInsensitiveOption);
  return problem.match(code).hasMatch() ? Role::Problem : Role::Domain;
}

void PddlEditor::setRole(Role role) {
  if (role == role_) return;
  role_ = role;
  model_->ownDomain.reset();
  model_->problem.reset();
  checkTimer_.start();
}

void PddlEditor::setFileName(const QString& fileName) {
  fileName_ = fileName;
  checkTimer_.start();
}

bool PddlEditor::loadFile(const QString& path, QString* error) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) {
    if (error) *error = f.errorString();
    return false;
  }
  const QString content = QString::fromUtf8(f.readAll());
  fileName_ = path;
  role_ = guessRole(content);
  model_->ownDomain.reset();
  model_->problem.reset();
  setText(content);
  // Opening a file is not an edit: undo must not empty the editor.
  SendScintilla(SCI_EMPTYUNDOBUFFER);
  setModified(false);
  checkNow();
  return true;
}

bool PddlEditor::saveFile(const QString& path, QString* error) {
  const QString target = path.isEmpty() ? fileName_ : path;
  if (target.isEmpty()) {
    if (error) *error = tr("no file name");
    return false;
  }
  QSaveFile f(target);
  if (!f.open(QIODevice::WriteOnly) || f.write(text().toUtf8()) < 0 || !f.commit()) {
    if (error) *error = f.errorString();
    return false;
  }
  if (target != fileName_) setFileName(target);
  setModified(false);
  return true;
}

void PddlEditor::setDomainText(const QString& text, const QString& fileName) {
  const QByteArray utf8 = text.toUtf8();
  Diagnostics diags;
  const std::string file = fileName.isEmpty() ? std::string("domain.pddl") : fileName.toStdString();
  auto domain = pddl::parseDomain(
      std::string_view(utf8.constData(), static_cast<std::size_t>(utf8.size())), file, diags);
  if (domain) pddl::checkDomain(*domain, diags);
  model_->givenDomain = std::move(domain);
  model_->givenFile = qs(file);
  model_->givenErrors = diags.errorCount();
  model_->givenSet = true;
  checkTimer_.start();
}

QString PddlEditor::parserFileName() const {
  if (!fileName_.isEmpty()) return fileName_;
  return role_ == Role::Domain ? QStringLiteral("untitled-domain.pddl")
                               : QStringLiteral("untitled-problem.pddl");
}

// --- theme ---------------------------------------------------------------

void PddlEditor::setDarkTheme(bool dark) {
  if (dark == dark_) return;
  dark_ = dark;
  applyTheme();
}

void PddlEditor::applyTheme() {
  lexer_->setDark(dark_);
  const QColor paper = lexer_->defaultPaper();
  const QColor text = lexer_->defaultColor();
  // STYLE_DEFAULT paints the area after the last line; QScintilla copies it
  // from the lexer only in setLexer().
  SendScintilla(SCI_STYLESETBACK, static_cast<unsigned long>(STYLE_DEFAULT), paper);
  SendScintilla(SCI_STYLESETFORE, static_cast<unsigned long>(STYLE_DEFAULT), text);
  if (dark_) {
    setMarginsBackgroundColor(QColor(0x1e, 0x1e, 0x1e));
    setMarginsForegroundColor(QColor(0x85, 0x85, 0x85));
    setCaretForegroundColor(QColor(0xae, 0xaf, 0xad));
    setCaretLineBackgroundColor(QColor(0x2a, 0x2d, 0x2e));
    setSelectionBackgroundColor(QColor(0x26, 0x4f, 0x78));
    setMatchedBraceBackgroundColor(QColor(0x3a, 0x3d, 0x41));
    setMatchedBraceForegroundColor(QColor(0xff, 0xd7, 0x00));
    setUnmatchedBraceForegroundColor(QColor(0xf1, 0x4c, 0x4c));
    setIndicatorForegroundColor(QColor(0xf1, 0x4c, 0x4c), errorIndicator_);
    setIndicatorForegroundColor(QColor(0xcc, 0xa7, 0x00), warningIndicator_);
    setMarkerBackgroundColor(QColor(0xf1, 0x4c, 0x4c), errorMarker_);
    setMarkerBackgroundColor(QColor(0xcc, 0xa7, 0x00), warningMarker_);
  } else {
    setMarginsBackgroundColor(QColor(0xf3, 0xf3, 0xf3));
    setMarginsForegroundColor(QColor(0x23, 0x78, 0x93));
    setCaretForegroundColor(QColor(0x00, 0x00, 0x00));
    setCaretLineBackgroundColor(QColor(0xf5, 0xf5, 0xf5));
    setSelectionBackgroundColor(QColor(0xad, 0xd6, 0xff));
    setMatchedBraceBackgroundColor(QColor(0xd7, 0xe8, 0xd7));
    setMatchedBraceForegroundColor(QColor(0x00, 0x00, 0x00));
    setUnmatchedBraceForegroundColor(QColor(0xe5, 0x14, 0x00));
    setIndicatorForegroundColor(QColor(0xe5, 0x14, 0x00), errorIndicator_);
    setIndicatorForegroundColor(QColor(0xbf, 0x88, 0x03), warningIndicator_);
    setMarkerBackgroundColor(QColor(0xe5, 0x14, 0x00), errorMarker_);
    setMarkerBackgroundColor(QColor(0xbf, 0x88, 0x03), warningMarker_);
  }
  setMarkerForegroundColor(paper, errorMarker_);
  setMarkerForegroundColor(paper, warningMarker_);
}

// --- diagnostics -----------------------------------------------------------

long PddlEditor::bytePosition(int line, int col) const {
  const long lines = std::max(1L, SendScintilla(SCI_GETLINECOUNT));
  const long l = std::clamp(static_cast<long>(line) - 1, 0L, lines - 1);
  const long start = SendScintilla(SCI_POSITIONFROMLINE, static_cast<unsigned long>(l));
  const long end = SendScintilla(SCI_GETLINEENDPOSITION, static_cast<unsigned long>(l));
  return std::clamp(start + std::max(0L, static_cast<long>(col) - 1), start, end);
}

void PddlEditor::checkNow() {
  checkTimer_.stop();
  const QByteArray utf8 = text().toUtf8();
  const std::string_view src(utf8.constData(), static_cast<std::size_t>(utf8.size()));
  const std::string file = parserFileName().toStdString();
  Diagnostics diags;
  if (role_ == Role::Domain) {
    auto domain = pddl::parseDomain(src, file, diags);
    if (domain) {
      pddl::checkDomain(*domain, diags);
      model_->ownDomain = std::move(domain);
    }
  } else {
    auto problem = pddl::parseProblem(src, file, diags);
    if (problem) {
      const SourceRange at = problem->domainName.range;
      if (model_->givenDomain) {
        pddl::checkProblem(*model_->givenDomain, *problem, diags);
        if (model_->givenErrors > 0) {
          diags.warning(file, at,
                        "the domain " + model_->givenFile.toStdString() + " has " +
                            std::to_string(model_->givenErrors) +
                            " error(s); fix them first, this check may be incomplete");
        }
      } else {
        diags.warning(file, at,
                      model_->givenSet ? "the domain could not be parsed: only this problem's "
                                         "syntax is checked"
                                       : "no domain to check against: only this problem's "
                                         "syntax is checked");
      }
      model_->problem = std::move(problem);
    }
  }

  QVector<EditorDiagnostic> fresh;
  for (const Diagnostic& d : diags.all()) {
    EditorDiagnostic e;
    e.line = static_cast<int>(d.range.begin.line);
    e.col = static_cast<int>(d.range.begin.col);
    e.endLine = static_cast<int>(d.range.end.line);
    e.endCol = static_cast<int>(d.range.end.col);
    e.severity = d.severity == Severity::Error     ? QStringLiteral("error")
                 : d.severity == Severity::Warning ? QStringLiteral("warning")
                                                   : QStringLiteral("note");
    e.message = qs(d.message);
    e.file = qs(d.file);
    fresh.push_back(std::move(e));
  }
  const bool changed = fresh != diagnostics_;
  diagnostics_ = std::move(fresh);
  // Redrawn even when unchanged: edits since the last check have moved the
  // old squiggles along with the text, which is not where the parser is now.
  showDiagnostics();
  rebuildOutline();
  if (changed) Q_EMIT diagnosticsChanged();
}

void PddlEditor::showDiagnostics() {
  const long length = SendScintilla(SCI_GETLENGTH);
  for (int ind : {errorIndicator_, warningIndicator_}) {
    SendScintilla(SCI_SETINDICATORCURRENT, static_cast<unsigned long>(ind));
    SendScintilla(SCI_INDICATORCLEARRANGE, 0UL, length);
  }
  markerDeleteAll(errorMarker_);
  markerDeleteAll(warningMarker_);

  const QString own = parserFileName();
  for (int i = 0; i < diagnostics_.size(); ++i) {
    const EditorDiagnostic& d = diagnostics_[i];
    if (d.file != own) continue;  // e.g. about the domain: that editor shows it
    const bool error = d.severity == QLatin1String("error");
    long b = bytePosition(d.line, d.col);
    long e = d.endLine > 0 ? bytePosition(d.endLine, d.endCol) : b;
    const long line = SendScintilla(SCI_LINEFROMPOSITION, static_cast<unsigned long>(b));
    const long lineStart = SendScintilla(SCI_POSITIONFROMLINE, static_cast<unsigned long>(line));
    const long lineEnd = SendScintilla(SCI_GETLINEENDPOSITION, static_cast<unsigned long>(line));
    // A range over several lines (a whole action) would underline a block;
    // the first line carries the marker and is enough to point at it.
    if (e > lineEnd || e < b) e = lineEnd;
    if (e <= b) {
      // Point diagnostics (the `(` that is never closed): underline the
      // token there so there is something to see and hover.
      auto at = [this](long p) {
        return static_cast<unsigned char>(
            SendScintilla(SCI_GETCHARAT, static_cast<unsigned long>(p)));
      };
      e = b;
      while (e < lineEnd && detail::isPddlNameChar(at(e))) ++e;
      if (e == b && b < lineEnd) e = b + 1;
      if (e == b && b > lineStart) b = b - 1;
    }
    if (e > b) {
      const int ind = error ? errorIndicator_ : warningIndicator_;
      SendScintilla(SCI_SETINDICATORCURRENT, static_cast<unsigned long>(ind));
      // The value is the diagnostic's index + 1, so hovering finds its
      // message even after edits have moved the squiggle.
      SendScintilla(SCI_SETINDICATORVALUE, static_cast<unsigned long>(i + 1));
      SendScintilla(SCI_INDICATORFILLRANGE, static_cast<unsigned long>(b), e - b);
    }
    markerAdd(static_cast<int>(line), error ? errorMarker_ : warningMarker_);
  }
}

QString PddlEditor::diagnosticAt(int line, int index) const {
  if (line < 0 || line >= lines()) return {};
  const long pos = positionFromLineIndex(line, std::max(0, index));
  if (pos < 0) return {};
  QStringList out;
  for (int ind : {errorIndicator_, warningIndicator_}) {
    const long v = SendScintilla(SCI_INDICATORVALUEAT, static_cast<unsigned long>(ind), pos);
    if (v > 0 && v <= diagnostics_.size()) {
      const EditorDiagnostic& d = diagnostics_[static_cast<int>(v - 1)];
      out << d.severity + QStringLiteral(": ") + d.message;
    }
  }
  return out.join(QLatin1Char('\n'));
}

void PddlEditor::onDwellStart(int position, int x, int y) {
  QString tip;
  if (position >= 0) {
    int line = 0;
    int index = 0;
    lineIndexFromPosition(position, &line, &index);
    tip = diagnosticAt(line, index);
  } else {
    // Over the margin: every message of that line.
    const long pos = SendScintilla(
        SCI_POSITIONFROMPOINT, static_cast<unsigned long>(std::max(0, x)), static_cast<long>(y));
    const int line = static_cast<int>(SendScintilla(
                         SCI_LINEFROMPOSITION, static_cast<unsigned long>(std::max(0L, pos)))) +
                     1;
    QStringList out;
    for (const EditorDiagnostic& d : diagnostics_) {
      if (d.file == parserFileName() && std::max(1, d.line) == line) {
        out << d.severity + QStringLiteral(": ") + d.message;
      }
    }
    tip = out.join(QLatin1Char('\n'));
  }
  if (!tip.isEmpty()) QToolTip::showText(viewport()->mapToGlobal(QPoint(x, y)), tip, viewport());
}

// --- outline ---------------------------------------------------------------

void PddlEditor::rebuildOutline() {
  QVector<OutlineItem> items;
  auto add = [&items](OutlineItem::Kind kind, const pddl::Name& n) {
    items.push_back({kind, qs(n.text), static_cast<int>(n.range.begin.line),
                     static_cast<int>(n.range.begin.col)});
  };
  if (role_ == Role::Domain && model_->ownDomain) {
    const pddl::Domain& d = *model_->ownDomain;
    for (const auto& t : d.types) add(OutlineItem::Kind::Type, t.name);
    for (const auto& c : d.constants) add(OutlineItem::Kind::Object, c.name);
    for (const auto& p : d.predicates) add(OutlineItem::Kind::Predicate, p.name);
    for (const auto& f : d.functions) add(OutlineItem::Kind::Function, f.name);
    for (const auto& a : d.actions) add(OutlineItem::Kind::Action, a.name);
  } else if (role_ == Role::Problem && model_->problem) {
    for (const auto& o : model_->problem->objects) add(OutlineItem::Kind::Object, o.name);
    // The AST keeps the facts but not where their sections start: find the
    // `:init` and `:goal` keywords heading a list directly inside `define`.
    const QByteArray utf8 = text().toUtf8();
    const std::string_view src(utf8.constData(), static_cast<std::size_t>(utf8.size()));
    const auto tokens = detail::tokenizePddl(src);
    int depth = 0;
    bool afterOpen = false;
    for (const Token& t : tokens) {
      if (t.kind == TokenKind::Comment) continue;
      if (t.kind == TokenKind::Open) {
        ++depth;
        afterOpen = true;
        continue;
      }
      if (t.kind == TokenKind::Close) {
        depth = std::max(0, depth - 1);
      } else if (afterOpen && depth == 2 && t.kind == TokenKind::Keyword) {
        const QString key = lowerText(src.substr(static_cast<std::size_t>(t.begin),
                                                 static_cast<std::size_t>(t.end - t.begin)));
        if (key == QLatin1String(":init") || key == QLatin1String(":goal")) {
          int line = 0;
          int index = 0;
          lineIndexFromPosition(t.begin, &line, &index);
          const long lineStart =
              SendScintilla(SCI_POSITIONFROMLINE, static_cast<unsigned long>(line));
          items.push_back(
              {key == QLatin1String(":init") ? OutlineItem::Kind::Init : OutlineItem::Kind::Goal,
               key.mid(1), line + 1, static_cast<int>(t.begin - lineStart) + 1});
        }
      }
      afterOpen = false;
    }
  }
  std::stable_sort(items.begin(), items.end(), [](const OutlineItem& a, const OutlineItem& b) {
    return a.line != b.line ? a.line < b.line : a.col < b.col;
  });
  if (items != outline_) {
    outline_ = std::move(items);
    Q_EMIT outlineChanged();
  }
}

// --- completion ------------------------------------------------------------

QStringList PddlEditor::completionsAt(int line, int index) const {
  if (lines() <= 0) return {};
  line = std::clamp(line, 0, lines() - 1);
  long pos = positionFromLineIndex(line, std::max(0, index));
  const long lineEnd = SendScintilla(SCI_GETLINEENDPOSITION, static_cast<unsigned long>(line));
  if (pos < 0 || pos > lineEnd) pos = lineEnd;
  const QByteArray utf8 = text().toUtf8();
  const std::string_view src(utf8.constData(), static_cast<std::size_t>(utf8.size()));
  const Context c = analyse(src, static_cast<int>(pos));
  if (c.inComment) return {};

  const pddl::Domain* domain = role_ == Role::Domain
                                   ? (model_->ownDomain ? &*model_->ownDomain : nullptr)
                                   : (model_->givenDomain ? &*model_->givenDomain : nullptr);
  const pddl::Problem* problem =
      role_ == Role::Problem && model_->problem ? &*model_->problem : nullptr;
  const QString section = c.section();

  QStringList predicates, functions, types, objects, actions;
  if (domain) {
    for (const auto& p : domain->predicates) predicates << qs(p.name.text);
    for (const auto& f : domain->functions) functions << qs(f.name.text);
    for (const auto& t : domain->types) types << qs(t.name.text);
    types << QStringLiteral("object");
    addNames(objects, domain->constants);
    for (const auto& a : domain->actions) actions << qs(a.name.text);
  }
  if (problem) addNames(objects, problem->objects);

  // Variables written anywhere in the enclosing section or action (its
  // parameters and quantifiers), except the one being typed.
  auto variables = [&c]() {
    QStringList vars;
    if (c.open.size() < 2) return vars;
    const std::size_t end = c.listEnd(c.open[1]);
    for (auto i = static_cast<std::size_t>(c.open[1]); i < end; ++i) {
      const Token& t = c.tokens[i];
      if (t.kind == TokenKind::Variable && t.begin != c.wordBegin)
        vars << c.tokenText(static_cast<int>(i));
    }
    return vars;
  };

  QStringList out;
  if (c.word.startsWith(QLatin1Char('?'))) {
    out = variables();
  } else if (c.word.startsWith(QLatin1Char(':'))) {
    if (section == QLatin1String(":requirements") && !c.head) {
      out = kRequirements;
    } else if (c.open.size() == 2 && c.head) {
      out = role_ == Role::Domain ? kDomainSections : kProblemSections;
    } else if (c.open.size() == 2 && section == QLatin1String(":action")) {
      out = kActionKeys;
    } else {
      out = kDomainSections + kProblemSections + kActionKeys + kRequirements;
    }
  } else if (c.head) {
    if (c.open.size() == 1) {
      out << QStringLiteral("define");
    } else if (c.open.size() == 2) {
      out << QStringLiteral("domain") << QStringLiteral("problem")
          << (role_ == Role::Domain ? kDomainSections : kProblemSections);
    } else if (section == QLatin1String(":predicates") || section == QLatin1String(":functions")) {
      // Declaring a new name: nothing to offer.
    } else if (section == QLatin1String(":init")) {
      out << predicates << QStringLiteral("=");
    } else if (section == QLatin1String(":metric")) {
      out << QStringLiteral("total-cost") << functions;
    } else {
      out << predicates << functions << kFormulaWords;
    }
  } else if (c.afterDash || c.headOf(c.open.size() - 1) == QLatin1String("either")) {
    out = types;
  } else if (section == QLatin1String(":requirements")) {
    out = kRequirements;
  } else if (section == QLatin1String(":types") || section == QLatin1String(":objects") ||
             section == QLatin1String(":constants") || section == QLatin1String(":predicates") ||
             section == QLatin1String(":functions")) {
    // Declaring new names: nothing to offer.
  } else if (c.open.size() >= 3 && domain) {
    // An argument: objects whose type fits the predicate's parameter.
    const QString head = c.headOf(c.open.size() - 1);
    const pddl::PredicateDecl* decl = nullptr;
    for (const auto& p : domain->predicates) {
      if (qs(p.name.text) == head) decl = &p;
    }
    if (decl && c.argIndex >= 0 && static_cast<std::size_t>(c.argIndex) < decl->params.size()) {
      const pddl::ObjectTable table(*domain, problem);
      for (const auto& o :
           table.objectsFitting(decl->params[static_cast<std::size_t>(c.argIndex)].types)) {
        out << qs(o);
      }
      if (section == QLatin1String(":action")) out << variables();
    } else {
      out << objects << types << predicates << actions << detail::pddlBuiltinWords();
    }
  } else {
    out << objects << types << predicates << actions << detail::pddlBuiltinWords();
  }

  QStringList filtered;
  for (const QString& s : out) {
    if (s.startsWith(c.word, Qt::CaseInsensitive)) filtered << s;
  }
  filtered.removeDuplicates();
  filtered.sort(Qt::CaseInsensitive);
  return filtered;
}

void PddlEditor::showCompletions() {
  int line = 0;
  int index = 0;
  getCursorPosition(&line, &index);
  const QStringList items = completionsAt(line, index);
  if (items.isEmpty()) return;
  // Bytes of the partial name before the caret, which Scintilla replaces.
  const long caret = SendScintilla(SCI_GETCURRENTPOS);
  long begin = caret;
  while (begin > 0 && detail::isPddlNameChar(static_cast<unsigned char>(
                          SendScintilla(SCI_GETCHARAT, static_cast<unsigned long>(begin - 1))))) {
    --begin;
  }
  // '?' is Scintilla's default image separator, and variables start with it.
  SendScintilla(SCI_AUTOCSETTYPESEPARATOR, static_cast<unsigned long>('\x1e'));
  SendScintilla(SCI_AUTOCSETSEPARATOR, static_cast<unsigned long>('\n'));
  SendScintilla(SCI_AUTOCSETIGNORECASE, 1UL);
  SendScintilla(SCI_AUTOCSETCASEINSENSITIVEBEHAVIOUR,
                static_cast<unsigned long>(SC_CASEINSENSITIVEBEHAVIOUR_IGNORECASE));
  SendScintilla(SCI_AUTOCSETORDER, static_cast<unsigned long>(SC_ORDER_PERFORMSORT));
  SendScintilla(SCI_AUTOCSETAUTOHIDE, 1UL);
  // Not `(`: Scintilla feeds the trigger character itself to the list just
  // opened, and a stop character would close it at once.
  SendScintilla(SCI_AUTOCSTOPS, static_cast<std::uintptr_t>(0), " )");
  const QByteArray list = items.join(QLatin1Char('\n')).toUtf8();
  SendScintilla(SCI_AUTOCSHOW, static_cast<std::uintptr_t>(caret - begin), list.constData());
}

void PddlEditor::onCharAdded(int ch) {
  if (ch == '(' || ch == '?' || ch == ':') showCompletions();
}

// --- editing commands ------------------------------------------------------

void PddlEditor::toggleComment() {
  int lineFrom = -1;
  int indexFrom = -1;
  int lineTo = -1;
  int indexTo = -1;
  getSelection(&lineFrom, &indexFrom, &lineTo, &indexTo);
  if (lineFrom < 0) {
    getCursorPosition(&lineFrom, &indexFrom);
    lineTo = lineFrom;
    indexTo = indexFrom;
  } else if (lineTo > lineFrom && indexTo == 0) {
    // A selection of whole lines ends at the start of the next one, which
    // the user did not mean to include (VS Code does the same).
    --lineTo;
  }
  struct LineInfo {
    long indent;  // bytes of leading blanks
    bool blank;
    bool commented;
    bool spaceAfter;  // `; x`: the space goes too when uncommenting
  };
  std::vector<LineInfo> info;
  auto charAt = [this](long p) {
    return static_cast<char>(SendScintilla(SCI_GETCHARAT, static_cast<unsigned long>(p)));
  };
  for (int l = lineFrom; l <= lineTo; ++l) {
    const long start = SendScintilla(SCI_POSITIONFROMLINE, static_cast<unsigned long>(l));
    const long end = SendScintilla(SCI_GETLINEENDPOSITION, static_cast<unsigned long>(l));
    long p = start;
    while (p < end && (charAt(p) == ' ' || charAt(p) == '\t')) ++p;
    info.push_back({p - start, p == end, p < end && charAt(p) == ';',
                    p + 1 < end && charAt(p) == ';' && charAt(p + 1) == ' '});
  }
  bool any = false;
  bool all = true;
  long minIndent = -1;
  for (const LineInfo& li : info) {
    if (li.blank) continue;
    any = true;
    all = all && li.commented;
    minIndent = minIndent < 0 ? li.indent : std::min(minIndent, li.indent);
  }
  if (!any) return;

  // The selection is put back by hand (Scintilla drops it on these edits),
  // following its text: an end point after the edited column moves with it.
  struct End {
    long line;
    long col;  // bytes
  };
  auto endOf = [this](long pos) {
    const long l = SendScintilla(SCI_LINEFROMPOSITION, static_cast<unsigned long>(pos));
    return End{l, pos - SendScintilla(SCI_POSITIONFROMLINE, static_cast<unsigned long>(l))};
  };
  End anchor = endOf(SendScintilla(SCI_GETANCHOR));
  End caret = endOf(SendScintilla(SCI_GETCURRENTPOS));
  const bool anchorFirst =
      anchor.line < caret.line || (anchor.line == caret.line && anchor.col < caret.col);

  beginUndoAction();
  for (std::size_t k = 0; k < info.size(); ++k) {
    const LineInfo& li = info[k];
    if (li.blank) continue;
    const long line = lineFrom + static_cast<long>(k);
    const long start = SendScintilla(SCI_POSITIONFROMLINE, static_cast<unsigned long>(line));
    if (all) {
      const long len = li.spaceAfter ? 2 : 1;
      SendScintilla(SCI_DELETERANGE, static_cast<unsigned long>(start + li.indent), len);
      for (End* end : {&anchor, &caret}) {
        if (end->line == line && end->col > li.indent)
          end->col = std::max(li.indent, end->col - len);
      }
    } else {
      SendScintilla(SCI_INSERTTEXT, static_cast<std::uintptr_t>(start + minIndent), "; ");
      for (End* end : {&anchor, &caret}) {
        // The start of a selection stays put at the column so the new `; `
        // is inside the selection, as in VS Code.
        const bool isStart = (end == &anchor) == anchorFirst && anchor.line != caret.line;
        if (end->line == line && (end->col > minIndent || (end->col == minIndent && !isStart))) {
          end->col += 2;
        }
      }
    }
  }
  endUndoAction();
  auto posOf = [this](const End& end) {
    const long start = SendScintilla(SCI_POSITIONFROMLINE, static_cast<unsigned long>(end.line));
    const long stop = SendScintilla(SCI_GETLINEENDPOSITION, static_cast<unsigned long>(end.line));
    return std::clamp(start + end.col, start, stop);
  };
  SendScintilla(SCI_SETSEL, static_cast<unsigned long>(posOf(anchor)), posOf(caret));
}

void PddlEditor::goTo(int line, int col) {
  const long pos = bytePosition(line, col);
  SendScintilla(SCI_GOTOPOS, static_cast<unsigned long>(pos));
  const long l = SendScintilla(SCI_LINEFROMPOSITION, static_cast<unsigned long>(pos));
  SendScintilla(SCI_ENSUREVISIBLEENFORCEPOLICY, static_cast<unsigned long>(l));
  SendScintilla(SCI_SCROLLCARET);
}

bool PddlEditor::goToDefinition(int line, int index) {
  if (lines() <= 0 || line < 0 || line >= lines()) return false;
  // Ranges in the AST must describe the text as it is now.
  if (checkTimer_.isActive()) checkNow();
  long pos = positionFromLineIndex(line, std::max(0, index));
  const long lineEnd = SendScintilla(SCI_GETLINEENDPOSITION, static_cast<unsigned long>(line));
  if (pos < 0 || pos > lineEnd) return false;
  const QByteArray utf8 = text().toUtf8();
  const std::string_view src(utf8.constData(), static_cast<std::size_t>(utf8.size()));
  // Extend to the end of the name under the caret, so the context sees it whole.
  while (pos < static_cast<long>(src.size()) &&
         detail::isPddlNameChar(static_cast<unsigned char>(src[static_cast<std::size_t>(pos)]))) {
    ++pos;
  }
  const Context c = analyse(src, static_cast<int>(pos));
  if (c.inComment || c.word.isEmpty()) return false;

  if (c.word.startsWith(QLatin1Char('?'))) {
    // The innermost quantifier binding it, else the action's parameters,
    // else its first occurrence in the innermost list (a predicate's).
    auto findIn = [&c](std::size_t from, std::size_t to) -> int {
      for (std::size_t i = from; i < to && i < c.tokens.size(); ++i) {
        if (c.tokens[i].kind == TokenKind::Variable && c.tokenText(static_cast<int>(i)) == c.word) {
          return c.tokens[i].begin;
        }
      }
      return -1;
    };
    int target = -1;
    for (std::size_t k = c.open.size(); k-- > 1 && target < 0;) {
      const QString head = c.headOf(k);
      if (head == QLatin1String("forall") || head == QLatin1String("exists")) {
        // `(forall (?x - t) ...)`: the list after the head declares.
        for (auto i = static_cast<std::size_t>(c.open[k]) + 1; i < c.tokens.size(); ++i) {
          if (c.tokens[i].kind == TokenKind::Open) {
            target = findIn(i, c.listEnd(static_cast<int>(i)));
            break;
          }
        }
      } else if (k == 1 && head == QLatin1String(":action")) {
        const std::size_t end = c.listEnd(c.open[1]);
        for (auto i = static_cast<std::size_t>(c.open[1]) + 1; i + 1 < end; ++i) {
          if (c.tokens[i].kind == TokenKind::Keyword &&
              c.tokenText(static_cast<int>(i)) == QLatin1String(":parameters") &&
              c.tokens[i + 1].kind == TokenKind::Open) {
            target = findIn(i + 1, c.listEnd(static_cast<int>(i + 1)));
            break;
          }
        }
      }
    }
    if (target < 0 && !c.open.empty()) {
      target = findIn(static_cast<std::size_t>(c.open.back()), c.listEnd(c.open.back()));
    }
    if (target < 0) return false;
    int l = 0;
    int i = 0;
    lineIndexFromPosition(target, &l, &i);
    setCursorPosition(l, i);
    ensureLineVisible(l);
    return true;
  }

  const pddl::Domain* domain = role_ == Role::Domain
                                   ? (model_->ownDomain ? &*model_->ownDomain : nullptr)
                                   : (model_->givenDomain ? &*model_->givenDomain : nullptr);
  const pddl::Problem* problem =
      role_ == Role::Problem && model_->problem ? &*model_->problem : nullptr;
  const QString domainFile = role_ == Role::Domain ? parserFileName() : model_->givenFile;

  struct Found {
    QString file;
    SourceRange range;
  };
  std::optional<Found> found;
  auto predicate = [&]() {
    if (!domain) return;
    for (const auto& p : domain->predicates) {
      if (qs(p.name.text) == c.word) found = Found{domainFile, p.name.range};
    }
    for (const auto& f : domain->functions) {
      if (!found && qs(f.name.text) == c.word) found = Found{domainFile, f.name.range};
    }
  };
  auto action = [&]() {
    if (!domain) return;
    for (const auto& a : domain->actions) {
      if (!found && qs(a.name.text) == c.word) found = Found{domainFile, a.name.range};
    }
  };
  auto type = [&]() {
    if (!domain) return;
    for (const auto& t : domain->types) {
      if (!found && qs(t.name.text) == c.word) found = Found{domainFile, t.name.range};
    }
  };
  auto object = [&]() {
    if (problem) {
      for (const auto& o : problem->objects) {
        if (!found && qs(o.name.text) == c.word) found = Found{parserFileName(), o.name.range};
      }
    }
    if (domain) {
      for (const auto& o : domain->constants) {
        if (!found && qs(o.name.text) == c.word) found = Found{domainFile, o.name.range};
      }
    }
  };
  // The same word may name a type, an object and an action (`dock` in the
  // Spot project); where it is written decides which is meant.
  if (c.head) {
    predicate();
    if (!found) action();
    if (!found) type();
    if (!found) object();
  } else if (c.afterDash || c.headOf(c.open.size() - 1) == QLatin1String("either")) {
    type();
    if (!found) object();
    if (!found) predicate();
    if (!found) action();
  } else {
    object();
    if (!found) type();
    if (!found) predicate();
    if (!found) action();
  }
  if (!found || found->range.begin.line == 0) return false;
  const int l = static_cast<int>(found->range.begin.line);
  const int col = static_cast<int>(found->range.begin.col);
  if (found->file == parserFileName()) {
    goTo(l, col);
  } else {
    Q_EMIT definitionRequested(found->file, l, col);
  }
  return true;
}

// --- input -----------------------------------------------------------------

namespace {

enum class Shortcut { None, Complete, Comment, Definition };

Shortcut shortcutOf(const QKeyEvent* e) {
  const auto mods = e->modifiers() & ~Qt::KeypadModifier;
  if (e->key() == Qt::Key_Space && mods == Qt::ControlModifier) return Shortcut::Complete;
  // Scintilla binds Ctrl+/ to "word part left"; VS Code users expect a comment.
  if (e->key() == Qt::Key_Slash && (mods & Qt::ControlModifier)) return Shortcut::Comment;
  if (e->key() == Qt::Key_F12 && mods == Qt::NoModifier) return Shortcut::Definition;
  return Shortcut::None;
}

}  // namespace

bool PddlEditor::event(QEvent* e) {
  // Claim our keys before a window-level QAction with the same shortcut does.
  if (e->type() == QEvent::ShortcutOverride &&
      shortcutOf(static_cast<QKeyEvent*>(e)) != Shortcut::None) {
    e->accept();
    return true;
  }
  return QsciScintilla::event(e);
}

void PddlEditor::keyPressEvent(QKeyEvent* e) {
  switch (shortcutOf(e)) {
    case Shortcut::Complete:
      showCompletions();
      e->accept();
      return;
    case Shortcut::Comment:
      toggleComment();
      e->accept();
      return;
    case Shortcut::Definition: {
      int line = 0;
      int index = 0;
      getCursorPosition(&line, &index);
      goToDefinition(line, index);
      e->accept();
      return;
    }
    case Shortcut::None: break;
  }
  QsciScintilla::keyPressEvent(e);
}

void PddlEditor::mouseReleaseEvent(QMouseEvent* e) {
  QsciScintilla::mouseReleaseEvent(e);
  if (e->button() != Qt::LeftButton || !(e->modifiers() & Qt::ControlModifier)) return;
  const QPoint p = e->position().toPoint();
  const long pos =
      SendScintilla(SCI_POSITIONFROMPOINTCLOSE, static_cast<unsigned long>(std::max(0, p.x())),
                    static_cast<long>(p.y()));
  if (pos < 0) return;
  int line = 0;
  int index = 0;
  lineIndexFromPosition(static_cast<int>(pos), &line, &index);
  goToDefinition(line, index);
}

}  // namespace tasp::widgets
