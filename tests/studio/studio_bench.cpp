// Studio performance figures (a benchmark, not a test: it prints numbers).
//
//   tests/studio/run-gui-test.sh build/release/tests/studio/studio_bench [SECONDS]
//
// For the Spot and bimanual projects: project open time; frame times while
// the plan plays at 1x, for the window at 1280x800 and for the 3D view
// alone at 1280x800 (frames counted by QOpenGLWidget::frameSwapped); and
// the longest stall of the UI event loop while the planner runs on its
// worker thread (a 2 ms timer; a stall is the gap between two of its ticks).
#include <QApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QTimer>
#include <algorithm>
#include <cstdio>
#include <vector>

#include "main_window.hpp"
#include "tasp/tamp/playback.hpp"
#include "tasp/widgets/scene_view.hpp"
#include "tasp/widgets/timeline.hpp"

namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}
double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(p * static_cast<double>(v.size())))];
}

void wait(int ms) {
  QEventLoop l;
  QTimer::singleShot(ms, &l, &QEventLoop::quit);
  l.exec();
}

// Frame intervals (ms) of `view` while the timeline plays for `seconds`.
std::vector<double> playFrames(tasp::widgets::Timeline* tl, tasp::widgets::SceneView* view,
                               double seconds) {
  std::vector<double> gaps;
  QElapsedTimer clock;
  qint64 last = -1;
  auto c = QObject::connect(view, &QOpenGLWidget::frameSwapped, [&] {
    const qint64 now = clock.nsecsElapsed();
    if (last >= 0) gaps.push_back(static_cast<double>(now - last) / 1e6);
    last = now;
  });
  tl->setTime(0);
  tl->setLooping(true);
  clock.start();
  tl->play();
  wait(static_cast<int>(seconds * 1000));
  tl->pause();
  QObject::disconnect(c);
  return gaps;
}

void report(const char* what, const std::vector<double>& gaps) {
  const double med = median(gaps);
  std::printf("  %-28s frames %4zu  median %6.1f ms (%5.1f fps)  p95 %6.1f ms\n", what,
              gaps.size() + 1, med, med > 0 ? 1000 / med : 0, percentile(gaps, 0.95));
}

}  // namespace

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  QApplication::setOrganizationName("tasp-bench");
  QApplication::setApplicationName("studio-bench");
  const double seconds = argc > 1 ? std::atof(argv[1]) : 5.0;
  for (const char* name : {"spot-erase-board", "bimanual-peanut-butter"}) {
    const QString project = QString(TASP_PROJECTS) + "/" + name + "/project.yaml";
    std::printf("%s\n", name);
    tasp::studio::MainWindow w;
    w.resize(1280, 800);
    w.show();
    wait(200);
    std::vector<double> opens;
    for (int i = 0; i < 3; ++i) {
      QElapsedTimer t;
      t.start();
      w.openProject(project);
      QApplication::processEvents();
      opens.push_back(static_cast<double>(t.nsecsElapsed()) / 1e6);
    }
    std::printf("  project open                 median %6.0f ms (3 opens; first %0.f ms)\n",
                median(opens), opens.front());

    // The event loop while planning: the longest gap between 2 ms ticks.
    std::vector<double> ticks;
    QElapsedTimer clock;
    qint64 last = -1;
    QTimer probe;
    probe.setTimerType(Qt::PreciseTimer);
    probe.setInterval(2);
    QObject::connect(&probe, &QTimer::timeout, [&] {
      const qint64 now = clock.nsecsElapsed();
      if (last >= 0) ticks.push_back(static_cast<double>(now - last) / 1e6);
      last = now;
    });
    QEventLoop done;
    bool solved = false;
    QObject::connect(&w, &tasp::studio::MainWindow::runFinished, &done, [&](bool s) {
      solved = s;
      done.quit();
    });
    clock.start();
    probe.start();
    QElapsedTimer planClock;
    planClock.start();
    w.run();
    done.exec();
    probe.stop();
    std::printf(
        "  planning run                 %s in %.2f s; UI stall: longest %.1f ms, p99 %.1f ms "
        "(%zu ticks)\n",
        solved ? "solved" : "NOT solved", static_cast<double>(planClock.elapsed()) / 1e3,
        ticks.empty() ? 0 : *std::max_element(ticks.begin(), ticks.end()), percentile(ticks, 0.99),
        ticks.size());
    if (!solved) continue;
    wait(200);
    report("window 1280x800", playFrames(w.timeline(), w.sceneView(), seconds));

    // The 3D view alone at 1280x800 (the window hidden, so that only this
    // view draws).
    w.hide();
    tasp::widgets::SceneView view;
    view.resize(1280, 800);
    view.show();
    view.setScene(w.loaded()->scene);
    wait(200);
    QObject::connect(w.timeline(), &tasp::widgets::Timeline::timeChanged, &view, [&](double t) {
      if (auto s = tasp::tamp::worldAt(*w.timeline()->plan(), t)) view.setState(*s);
    });
    report("3D view alone 1280x800", playFrames(w.timeline(), &view, seconds));
    std::printf("  mesh triangles drawn         %zu\n", view.drawnMeshTriangles());
  }
  return 0;
}
