// tasp-studio: the desktop application (main_window.hpp).
//
//   tasp-studio [--package-path DIR]... [PROJECT | FOLDER | ROBOT.urdf]
//   tasp-studio PROJECT --plan [--time T | --action K] --screenshot F.png [--size WxH]
//   tasp-studio PROJECT --plan --frames DIR [--from T0] [--to T1] [--fps N] [--video F.mp4]
//
// The second form is for documentation images and tests: it opens the
// project, plans (with --plan), scrubs to time T or the start of action K
// (1-based), writes a screenshot of the window (or of the 3D view alone with
// --view-only) and exits: 0 when written, 12 when planning found no plan,
// 31 for a project with errors or a bad argument, 40 when the image cannot
// be written. It shows no dialog and ignores the user's saved layout, theme
// and autosaves (MainWindow::Mode::Scripted), so its output depends only on
// its arguments; the run's summary (the status bar's text) goes to stdout.
#include <QApplication>
#include <QEventLoop>
#include <QTimer>
#include <cstdio>

#include "main_window.hpp"
#include "studio_command_line.hpp"
#include "tasp/widgets/plan_panels.hpp"
#include "tasp/widgets/scene_view.hpp"
#include "tasp/widgets/timeline.hpp"
#include "tasp_version.hpp"

namespace {

constexpr int kNoPlan = 12;
constexpr int kInputError = 31;
constexpr int kCannotWrite = 40;

int fail(int code, const QString& message) {
  std::fprintf(stderr, "tasp-studio: %s\n", message.toLocal8Bit().constData());
  return code;
}

void nameApplication() {
  QCoreApplication::setApplicationName("tasp-studio");
  QCoreApplication::setOrganizationName("tasp");
  // "0.1.0 (git 5766cd6)": --version prints it, the About box shows it.
  QCoreApplication::setApplicationVersion(TASP_VERSION_STRING);
}

void printSummary(const tasp::studio::MainWindow& w) {
  std::printf("%s\n", w.runStatus().toLocal8Bit().constData());
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  // Parsed before any QApplication: --help, --version and bad arguments
  // need no display.
  QStringList raw;
  for (int i = 0; i < argc; ++i) raw << QString::fromLocal8Bit(argv[i]);
  tasp::studio::StudioCommandLine cli;
  switch (cli.parse(raw)) {
    case tasp::studio::StudioCommandLine::Outcome::Help: {
      const QCoreApplication core(argc, argv);  // the help text takes the name from it
      nameApplication();
      std::printf("%s", cli.helpText().toLocal8Bit().constData());
      return 0;
    }
    case tasp::studio::StudioCommandLine::Outcome::Version:
      std::printf("tasp-studio %s\n", TASP_VERSION_STRING);
      return 0;
    case tasp::studio::StudioCommandLine::Outcome::Error: return fail(kInputError, cli.error());
    case tasp::studio::StudioCommandLine::Outcome::Run: break;
  }
  const tasp::studio::StudioArguments& a = cli.arguments();

  QApplication app(argc, argv);
  nameApplication();
  const bool scripted = a.scripted();
  tasp::studio::MainWindow w(scripted ? tasp::studio::MainWindow::Mode::Scripted
                                      : tasp::studio::MainWindow::Mode::Interactive);
  w.setPackagePaths(a.packagePaths);
  if (a.dark) w.setDarkTheme(true);
  if (a.trail) w.setTrailShown(true);
  if (scripted) {
    // Exactly --size: an explicit minimum keeps the docks' minimum sizes
    // from growing the window past it.
    w.setMinimumSize(200, 200);
    w.resize(a.size);
  }
  w.show();
  if (a.project.endsWith(".urdf", Qt::CaseInsensitive)) {
    const bool ok = w.openRobot(tasp::widgets::rememberedRobotSource(a.project));
    if (scripted && !ok) return fail(kInputError, "cannot open " + a.project);
  } else if (!a.project.isEmpty() && !w.openProject(a.project))
    return scripted ? fail(kInputError, "cannot open " + a.project + ": no such project file")
                    : QApplication::exec();
  if (!scripted) {
    if (a.plan) QTimer::singleShot(0, &w, [&w] { w.run(); });
    return QApplication::exec();
  }

  // Scripted: plan, scrub, shoot, exit.
  if (a.plan) {
    if (!w.loaded() || !w.loaded()->ok())
      return fail(kInputError, "the project has errors:\n" + w.problemLines().join("\n"));
    QEventLoop loop;
    bool solved = false;
    QObject::connect(&w, &tasp::studio::MainWindow::runFinished, &loop, [&](bool s) {
      solved = s;
      loop.quit();
    });
    if (!w.run()) return fail(kInputError, "the planner did not start");
    loop.exec();
    printSummary(w);
    if (!solved) return fail(kNoPlan, "no plan; see the refinement log");
    const auto& plan = *w.timeline()->plan();
    const int actions = static_cast<int>(plan.actions.size());
    if (a.action) {
      if (*a.action > actions)
        return fail(kInputError,
                    QString("--action %1: the plan has %2 actions").arg(*a.action).arg(actions));
      w.timeline()->setAction(*a.action - 1);
    } else if (a.time) {
      if (*a.time > plan.duration)
        return fail(kInputError,
                    QString("--time %1: the plan ends at %2 s").arg(*a.time).arg(plan.duration));
      w.timeline()->setTime(*a.time);
    }
    if (a.failure && !w.refinementTree()->selectFirstFailure())
      std::fprintf(stderr, "tasp-studio: the run had no failed attempt to show\n");
  }
  // Let layouts settle and the 3D view draw a frame at its final size.
  for (int i = 0; i < 5; ++i) {
    QApplication::processEvents();
    QEventLoop wait;
    QTimer::singleShot(20, &wait, &QEventLoop::quit);
    wait.exec();
  }
  if (!a.frames.isEmpty()) {
    const double t1 = a.to ? *a.to : w.timeline()->plan()->duration;
    QString error;
    const int n = w.exportFrames(a.frames, a.from, t1, a.fps, a.viewOnly, a.video, &error);
    if (n < 0) return fail(kCannotWrite, error);
    std::fprintf(stderr, "tasp-studio: wrote %d frames into %s\n", n,
                 a.frames.toLocal8Bit().constData());
    return 0;
  }
  const QImage image = a.viewOnly ? w.sceneView()->grab() : w.grab().toImage();
  if (!a.viewOnly && image.size() != a.size)
    return fail(kCannotWrite, QString("the window could not be made %1x%2 (it is %3x%4)")
                                  .arg(a.size.width())
                                  .arg(a.size.height())
                                  .arg(image.width())
                                  .arg(image.height()));
  if (image.isNull() || !image.save(a.screenshot, "PNG"))
    return fail(kCannotWrite, "cannot write " + a.screenshot);
  std::fprintf(stderr, "tasp-studio: wrote %s (%dx%d)\n", a.screenshot.toLocal8Bit().constData(),
               image.width(), image.height());
  return 0;
}
