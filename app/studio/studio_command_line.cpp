#include "studio_command_line.hpp"

#include <cmath>

namespace tasp::studio {

namespace {

const QCommandLineOption kPackage("package-path",
                                  "Folder searched first for ROS packages (package:// URIs); "
                                  "repeatable.",
                                  "DIR");
const QCommandLineOption kPlan("plan", "Run the planner once the project is open.");
const QCommandLineOption kTime("time", "Scrub to this time (seconds) of the plan (needs --plan).",
                               "T");
const QCommandLineOption kAction("action",
                                 "Scrub to the start of action K (1-based; needs --plan).", "K");
const QCommandLineOption kShot("screenshot", "Write a PNG screenshot and exit.", "F.png");
const QCommandLineOption kSize("size", "Window size for the screenshot (exactly).", "WxH",
                               "1280x800");
const QCommandLineOption kViewOnly("view-only", "Screenshot the 3D view alone.");
const QCommandLineOption kDark("dark", "Use the dark theme.");
const QCommandLineOption kTrail("trail", "Draw the current action's end-effector trail.");
const QCommandLineOption kFailure(
    "failure", "Show the first failed refinement attempt (3D and details; needs --plan).");
const QCommandLineOption kFrames("frames", "Write PNG frames of the plan into DIR and exit.",
                                 "DIR");
const QCommandLineOption kFrom("from", "First frame time (seconds).", "T0", "0");
const QCommandLineOption kTo("to", "Last frame time (seconds; default: the plan's end).", "T1");
const QCommandLineOption kFps("fps", "Frames per second of plan time.", "N", "30");
const QCommandLineOption kVideo("video", "Also make a video of the frames (needs ffmpeg).", "F");

constexpr int kMinSide = 200, kMaxSide = 8000;

// QApplication's own options (`-platform offscreen`, `-style fusion`, ...),
// which it takes out of argv itself; dropped here so the parser, which runs
// before QApplication exists, does not refuse them.
QStringList withoutQtOptions(const QStringList& arguments) {
  static const QStringList withValue{
      "platform",        "platformpluginpath", "platformtheme", "plugin",
      "qwindowgeometry", "qwindowicon",        "qwindowtitle",  "session",
      "display",         "geometry",           "style",         "stylesheet"};
  static const QStringList flags{"reverse", "widgetcount", "nograb",       "dograb",
                                 "sync",    "testability", "qmljsdebugger"};
  QStringList kept;
  for (qsizetype i = 0; i < arguments.size(); ++i) {
    const QString& a = arguments[i];
    if (i == 0 || !a.startsWith('-') || a == "--" || a == "-") {
      kept << a;
      continue;
    }
    QString name = a.mid(a.startsWith("--") ? 2 : 1);
    const bool inlineValue = name.contains('=');
    name = name.section('=', 0, 0);
    if (withValue.contains(name)) {
      if (!inlineValue) ++i;  // its value
      continue;
    }
    if (flags.contains(name)) continue;
    kept << a;
  }
  return kept;
}

// A finite number >= 0 (QString::toDouble accepts "nan" and "inf").
std::optional<double> seconds(const QString& text) {
  bool ok = false;
  const double v = text.toDouble(&ok);
  if (!ok || !std::isfinite(v) || v < 0) return std::nullopt;
  return v;
}

}  // namespace

StudioCommandLine::StudioCommandLine() {
  parser_.setApplicationDescription("TASP Studio: author, run and scrub TASP plans.");
  parser_.addHelpOption();
  parser_.addVersionOption();
  parser_.addPositionalArgument("project",
                                "Project file to open (project.yaml), a folder holding one, or a "
                                "robot's URDF (its SRDF and package folders as last chosen)",
                                "[PROJECT]");
  parser_.addOptions({kPlan, kTime, kAction, kShot, kSize, kViewOnly, kDark, kTrail, kFailure,
                      kFrames, kFrom, kTo, kFps, kVideo, kPackage});
}

StudioCommandLine::Outcome StudioCommandLine::parse(const QStringList& arguments) {
  if (!parser_.parse(withoutQtOptions(arguments))) {
    const QStringList unknown = parser_.unknownOptionNames();
    error_ = unknown.isEmpty()
                 ? parser_.errorText()
                 : QString("unknown option %1%2 (see --help)")
                       .arg(unknown.first().size() == 1 ? "-" : "--", unknown.first());
    return Outcome::Error;
  }
  if (parser_.isSet("help")) return Outcome::Help;
  if (parser_.isSet("version")) return Outcome::Version;
  return validate() ? Outcome::Run : Outcome::Error;
}

bool StudioCommandLine::validate() {
  auto refuse = [this](const QString& message) {
    error_ = message;
    return false;
  };
  const QStringList positional = parser_.positionalArguments();
  if (positional.size() > 1)
    return refuse("one PROJECT at most, got " + positional.join(' ') + " (see --help)");
  args_.project = positional.value(0);
  args_.packagePaths = parser_.values(kPackage);
  args_.plan = parser_.isSet(kPlan);
  args_.screenshot = parser_.value(kShot);
  args_.frames = parser_.value(kFrames);
  args_.viewOnly = parser_.isSet(kViewOnly);
  args_.dark = parser_.isSet(kDark);
  args_.trail = parser_.isSet(kTrail);
  args_.failure = parser_.isSet(kFailure);
  args_.video = parser_.value(kVideo);

  const QString sizeText = parser_.value(kSize);
  const QStringList wh = sizeText.split('x');
  bool okW = false, okH = false;
  const int width = wh.value(0).toInt(&okW), height = wh.value(1).toInt(&okH);
  if (wh.size() != 2 || !okW || !okH || width < kMinSide || height < kMinSide || width > kMaxSide ||
      height > kMaxSide)
    return refuse(QString("--size must be WxH with both in [%1, %2], got %3")
                      .arg(kMinSide)
                      .arg(kMaxSide)
                      .arg(sizeText));
  args_.size = QSize(width, height);

  if (parser_.isSet(kTime) && parser_.isSet(kAction))
    return refuse("--time and --action both say where to scrub: give one");
  if (parser_.isSet(kTime)) {
    args_.time = seconds(parser_.value(kTime));
    if (!args_.time) return refuse("--time takes seconds >= 0, got " + parser_.value(kTime));
    if (!args_.plan) return refuse("--time needs --plan (there is no plan to scrub)");
  }
  if (parser_.isSet(kAction)) {
    bool ok = false;
    const int k = parser_.value(kAction).toInt(&ok);
    if (!ok || k < 1)
      return refuse("--action takes an action number from 1, got " + parser_.value(kAction));
    if (!args_.plan) return refuse("--action needs --plan (there is no plan to scrub)");
    args_.action = k;
  }
  if (args_.failure && !args_.plan) return refuse("--failure needs --plan");

  const auto from = seconds(parser_.value(kFrom));
  if (!from) return refuse("--from takes seconds >= 0, got " + parser_.value(kFrom));
  args_.from = *from;
  if (parser_.isSet(kTo)) {
    args_.to = seconds(parser_.value(kTo));
    if (!args_.to || *args_.to < args_.from)
      return refuse("--to takes seconds >= --from, got " + parser_.value(kTo));
  }
  bool okFps = false;
  args_.fps = parser_.value(kFps).toDouble(&okFps);
  if (!okFps || !std::isfinite(args_.fps) || args_.fps <= 0 || args_.fps > 1000)
    return refuse("--fps takes a number in (0, 1000], got " + parser_.value(kFps));

  if (args_.scripted() && args_.project.isEmpty())
    return refuse("--screenshot and --frames need a PROJECT");
  if (!args_.frames.isEmpty() && !args_.plan) return refuse("--frames needs --plan");
  return true;
}

}  // namespace tasp::studio
