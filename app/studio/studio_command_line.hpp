#pragma once
// tasp-studio's command line: the options, their parsing and the validation
// of every value, done before any QApplication exists. That order is what
// lets --help and --version answer without a display, and what makes a bad
// value (`--action x`) an exit-31 error naming the argument instead of a
// window that silently ignores it.
#include <QCommandLineParser>
#include <QSize>
#include <QString>
#include <QStringList>
#include <optional>

namespace tasp::studio {

// The validated arguments of one tasp-studio invocation.
struct StudioArguments {
  QString project;  // PROJECT | FOLDER | ROBOT.urdf; empty: none given
  QStringList packagePaths;
  bool plan = false;
  std::optional<double> time;  // --time T: seconds into the plan, >= 0
  std::optional<int> action;   // --action K: 1-based
  QString screenshot;          // --screenshot F.png
  QSize size{1280, 800};       // --size WxH: the screenshot's size exactly
  bool viewOnly = false;
  bool dark = false;
  bool trail = false;
  bool failure = false;
  QString frames;  // --frames DIR
  double from = 0;
  std::optional<double> to;
  double fps = 30;
  QString video;

  // Scripted mode: open, (plan,) write pictures and exit; never a dialog,
  // nothing read from or written to the user's settings.
  [[nodiscard]] bool scripted() const { return !screenshot.isEmpty() || !frames.isEmpty(); }
};

class StudioCommandLine {
 public:
  enum class Outcome { Run, Help, Version, Error };

  StudioCommandLine();
  // `arguments` as in argv (the program first). Needs no QCoreApplication.
  Outcome parse(const QStringList& arguments);
  [[nodiscard]] const StudioArguments& arguments() const { return args_; }
  // What was wrong, naming the argument ("--time takes seconds >= 0, got abc").
  [[nodiscard]] const QString& error() const { return error_; }
  // The --help text; needs a QCoreApplication (Qt takes the program name
  // from it).
  [[nodiscard]] QString helpText() const { return parser_.helpText(); }

 private:
  bool validate();

  QCommandLineParser parser_;
  StudioArguments args_;
  QString error_;
};

}  // namespace tasp::studio
