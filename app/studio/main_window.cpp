// See main_window.hpp.
#include "main_window.hpp"

#include <Qsci/qscilexeryaml.h>
#include <Qsci/qsciscintilla.h>

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QCloseEvent>
#include <QComboBox>
#include <QDateTime>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QEventLoop>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHeaderView>
#include <QIcon>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QLineEdit>
#include <QMenuBar>
#include <QMessageBox>
#include <QMetaEnum>
#include <QPlainTextEdit>
#include <QProcess>
#include <QProgressDialog>
#include <QPushButton>
#include <QSaveFile>
#include <QSettings>
#include <QSpinBox>
#include <QSplitter>
#include <QStandardPaths>
#include <QStatusBar>
#include <QStyleFactory>
#include <QTabWidget>
#include <QTextBrowser>
#include <QTimer>
#include <QToolBar>
#include <QTreeWidget>
#include <QUndoCommand>
#include <QUndoStack>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "disk_change_watch.hpp"
#include "frame_exporter.hpp"
#include "problems_panel.hpp"
#include "tasp/common/files.hpp"
#include "tasp/motion/motion.hpp"
#include "tasp/project/planner_options.hpp"
#include "tasp/project/trust.hpp"
#include "tasp/project/yaml_edit.hpp"
#include "tasp/scene/scene_file.hpp"
#include "tasp/skills/envelope_geometry.hpp"
#include "tasp/symbolic/search.hpp"
#include "tasp/tamp/playback.hpp"
#include "tasp/widgets/batch_panel.hpp"
#include "tasp/widgets/envelope_panel.hpp"
#include "tasp/widgets/find_replace_bar.hpp"
#include "tasp/widgets/pddl_editor.hpp"
#include "tasp/widgets/plan_panels.hpp"
#include "tasp/widgets/robot_project_dialog.hpp"
#include "tasp/widgets/run_history.hpp"
#include "tasp/widgets/scene_panel.hpp"
#include "tasp/widgets/scene_view.hpp"
#include "tasp/widgets/timeline.hpp"
#include "welcome_page.hpp"

// The resources (resources/tasp_studio.qrc) are compiled into this static
// library; whoever links it registers them before they are read.
static void initStudioResources() { Q_INIT_RESOURCE(tasp_studio); }

namespace tasp::studio {

namespace {

constexpr int kMaxRecent = 8;
constexpr int kAutosaveMs = 30000;

QString absolute(const QString& p) { return QFileInfo(p).absoluteFilePath(); }

// Where the autosaved copy of a document lives: next to it, hidden.
QString autosavePath(const QString& file) {
  const QFileInfo fi(file);
  return fi.absolutePath() + "/." + fi.fileName() + ".tasp-autosave";
}

QString readAll(const QString& path, bool* ok = nullptr) {
  QFile f(path);
  const bool opened = f.open(QIODevice::ReadOnly);
  if (ok) *ok = opened;
  return opened ? QString::fromUtf8(f.readAll()) : QString();
}

// A theme of resources/themes (NAME.json: QPalette colour roles by name and
// their colours) over Fusion's standard palette.
QPalette themePalette(const QString& name) {
  QPalette p = QApplication::style()->standardPalette();
  QFile f(":/themes/" + name + ".json");
  if (!f.open(QIODevice::ReadOnly)) return p;
  const QJsonObject roles = QJsonDocument::fromJson(f.readAll()).object();
  const QMetaEnum names = QMetaEnum::fromType<QPalette::ColorRole>();
  for (auto it = roles.begin(); it != roles.end(); ++it) {
    bool known = false;
    const int role = names.keyToValue(it.key().toLatin1().constData(), &known);
    if (known) p.setColor(static_cast<QPalette::ColorRole>(role), QColor(it.value().toString()));
  }
  return p;
}

bool writeAll(const QString& path, const QString& text) {
  QSaveFile f(path);  // atomic: a crash while saving never leaves half a file
  if (!f.open(QIODevice::WriteOnly)) return false;
  f.write(text.toUtf8());
  return f.commit();
}

QString severityName(Severity s) {
  switch (s) {
    case Severity::Error: return "error";
    case Severity::Warning: return "warning";
    case Severity::Note: return "note";
  }
  return "error";
}

// A setting's text as written into the project file: a choice is a name
// (quoted when YAML would read it as something else); numbers and booleans
// are written as they are.
std::string plannerYamlValue(const std::string& key, const std::string& value) {
  for (const auto& o : project::plannerOptions())
    if (o.key == key && o.kind == project::PlannerOption::Kind::Choice)
      return project::yamlString(value);
  return value;
}

// One planner setting changed in the form. Doing and undoing both write the
// value into the project file's text (a yaml_edit, one undo step of its
// editor too), so the text stays the one source of truth whichever undo the
// user reaches for.
class SettingCommand : public QUndoCommand {
 public:
  SettingCommand(std::string key, std::string before, std::string after,
                 std::function<void(const std::string& key, const std::string& value)> apply)
      : key_(std::move(key)),
        before_(std::move(before)),
        after_(std::move(after)),
        apply_(std::move(apply)) {
    setText(QString::fromStdString("set " + key_ + " to " + after_));
  }
  void undo() override { apply_(key_, before_); }
  void redo() override { apply_(key_, after_); }

 private:
  std::string key_, before_, after_;
  std::function<void(const std::string&, const std::string&)> apply_;
};

}  // namespace

MainWindow::MainWindow(Mode mode, QWidget* parent) : QMainWindow(parent), mode_(mode) {
  initStudioResources();
  setWindowIcon(QIcon(":/icons/tasp-studio.svg"));
  setObjectName("TaspStudio");
  setWindowTitle("TASP Studio");
  resize(1400, 900);
  runner_ = new widgets::PlanRunner(this);
  settingsUndo_ = new QUndoStack(this);
  diskWatch_ = new DiskChangeWatch(this);
  connect(diskWatch_, &DiskChangeWatch::changed, this, [this](const QString& path) {
    const QString msg = tr("%1 was changed on disk by another program; saving it will ask "
                           "before overwriting")
                            .arg(path);
    appendLog(msg);
    statusBar()->showMessage(msg, 10000);
  });
  buildPanels();
  buildActions();
  connect(runner_, &widgets::PlanRunner::progressChanged, this, &MainWindow::onProgress);
  connect(runner_, &widgets::PlanRunner::started, this,
          [this](int) { runGeneration_ = projectGeneration_; });
  connect(runner_, &widgets::PlanRunner::finished, this, &MainWindow::onRunFinished);
  connect(
      runner_, &widgets::PlanRunner::message, this,
      [this](const QString& kind, const QString& text) { appendLog("[" + kind + "] " + text); });
  auto* autosaveTimer = new QTimer(this);
  autosaveTimer->setInterval(kAutosaveMs);
  connect(autosaveTimer, &QTimer::timeout, this, &MainWindow::autosave);
  if (mode_ == Mode::Scripted) {
    trustPrompt_ = false;  // a screenshot runs nothing, asks nothing
    setDarkTheme(false);
  } else {
    autosaveTimer->start();
    QSettings st;
    restoreGeometry(st.value("window/geometry").toByteArray());
    restoreState(st.value("window/state").toByteArray());
    setDarkTheme(st.value("window/dark", false).toBool());
  }
  rebuildRecentMenu();
  raiseStartPanel();
  updateTitle();
}

void MainWindow::raiseStartPanel() {
  // The welcome page while nothing is open, the 3D view once something is.
  if (QDockWidget* d = panelDock(loaded_ ? "view" : "welcome")) d->raise();
}

MainWindow::~MainWindow() = default;

void MainWindow::buildActions() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(tr("&New Project..."), QKeySequence::New, this, &MainWindow::newProject)
      ->setObjectName("newProject");
  file->addAction(tr("New Project from &Robot..."), this, &MainWindow::newProjectFromRobot)
      ->setObjectName("newProjectFromRobot");
  file->addAction(tr("&Open..."), QKeySequence::Open, this, &MainWindow::openDialog);
  recentMenu_ = file->addMenu(tr("Open &Recent"));
  file->addAction(tr("Open &Plan..."), this, [this] {
    if (projectPath_.isEmpty()) {
      statusBar()->showMessage(tr("Open the project the plan was made for first"), 5000);
      return;
    }
    const QString f = QFileDialog::getOpenFileName(this, tr("Open Plan"), QString(),
                                                   tr("Refined plans (*.json)"));
    if (!f.isEmpty()) openPlanFile(projectPath_, f, QFileInfo(f).fileName());
  });
  file->addAction(tr("Open &Batch Results..."), this, [this] {
    const QString dir =
        QFileDialog::getExistingDirectory(this, tr("Open Batch Results"), batchPanel_->folder());
    if (dir.isEmpty()) return;
    if (auto* d = findChild<QDockWidget*>("dock.batch")) {
      d->show();
      d->raise();
    }
    batchPanel_->openResults(dir);
  });
  file->addSeparator();
  file->addAction(tr("&Save"), QKeySequence::Save, this, [this] { saveCurrent(); });
  file->addAction(tr("Save &As..."), QKeySequence::SaveAs, this, [this] { saveCurrentAs(); });
  file->addAction(tr("Save A&ll"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S), this,
                  [this] { saveAll(); });
  file->addSeparator();
  file->addAction(tr("Export &Screenshot..."), this, [this] {
    const QString f =
        QFileDialog::getSaveFileName(this, tr("Screenshot"), "tasp.png", tr("PNG images (*.png)"));
    if (!f.isEmpty() && !view_->grab().save(f))
      QMessageBox::warning(this, tr("Screenshot"), tr("Cannot write %1").arg(f));
  });
  file->addAction(tr("Export &Frames..."), this, [this] {
    if (!plan_) return;
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Export Frames to Folder"));
    if (dir.isEmpty()) return;
    QString error;
    auto* exporter = startFrameExport(
        dir, 0, plan_->duration, 30, true,
        QStandardPaths::findExecutable("ffmpeg").isEmpty() ? QString() : dir + "/plan.mp4", &error);
    if (!exporter) {
      QMessageBox::warning(this, tr("Export Frames"), error);
      return;
    }
    // Window-modal: the window keeps drawing and answering, only its input
    // waits; Cancel stops the export after the frame being written.
    auto* dialog = new QProgressDialog(tr("Exporting frames to %1").arg(dir), tr("Cancel"), 0,
                                       exporter->total(), this);
    dialog->setWindowModality(Qt::WindowModal);
    dialog->setMinimumDuration(0);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    connect(exporter, &FrameExporter::progress, dialog, &QProgressDialog::setValue);
    connect(dialog, &QProgressDialog::canceled, exporter, &FrameExporter::cancel);
    connect(exporter, &FrameExporter::finished, this,
            [this, dialog, dir](int n, bool cancelled, const QString& why) {
              dialog->close();
              if (!why.isEmpty())
                QMessageBox::warning(this, tr("Export Frames"), why);
              else
                statusBar()->showMessage((cancelled ? tr("Cancelled: wrote %1 frames to %2")
                                                    : tr("Wrote %1 frames to %2"))
                                             .arg(n)
                                             .arg(dir),
                                         5000);
            });
  });
  file->addAction(tr("Export Plan &JSON..."), this, [this] {
    if (!plan_) return;
    const QString f =
        QFileDialog::getSaveFileName(this, tr("Plan"), "plan.json", tr("Refined plans (*.json)"));
    if (!f.isEmpty() && !writeAll(f, QString::fromStdString(tamp::refinedPlanJson(*plan_))))
      QMessageBox::warning(this, tr("Plan"), tr("Cannot write %1").arg(f));
  });
  file->addSeparator();
  file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);

  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  edit->addAction(tr("&Undo"), QKeySequence::Undo, this, [this] {
    if (settingsPanel_->isAncestorOf(QApplication::focusWidget()))
      settingsUndo_->undo();
    else if (auto* e = undoTarget())
      e->undo();
  });
  edit->addAction(tr("&Redo"), QKeySequence::Redo, this, [this] {
    if (settingsPanel_->isAncestorOf(QApplication::focusWidget()))
      settingsUndo_->redo();
    else if (auto* e = undoTarget())
      e->redo();
  });

  edit->addSeparator();
  // Find/Replace in the current editor tab (widgets/find_replace_bar).
  auto showFindBar = [this](bool replace) {
    if (auto* d = panelDock("editors")) {
      d->show();
      d->raise();
    }
    findBar_->setEditor(qobject_cast<QsciScintilla*>(tabs_->currentWidget()));
    replace ? findBar_->showReplace() : findBar_->showFind();
  };
  edit->addAction(tr("&Find..."), QKeySequence::Find, this, [showFindBar] { showFindBar(false); });
  edit->addAction(tr("Find and &Replace..."), QKeySequence(Qt::CTRL | Qt::Key_H), this,
                  [showFindBar] { showFindBar(true); });
  edit->addAction(tr("Find &Next"), QKeySequence::FindNext, this, [this] { findBar_->findNext(); });
  edit->addAction(tr("Find &Previous"), QKeySequence::FindPrevious, this,
                  [this] { findBar_->findPrevious(); });

  QMenu* runMenu = menuBar()->addMenu(tr("&Run"));
  runAction_ =
      runMenu->addAction(tr("&Run Planner"), QKeySequence(Qt::Key_F5), this, [this] { run(); });
  cancelAction_ = runMenu->addAction(tr("&Cancel"), QKeySequence(Qt::SHIFT | Qt::Key_F5), this,
                                     &MainWindow::cancelRun);
  cancelAction_->setEnabled(false);
  runMenu->addAction(tr("Run &Batch..."), this, [this] {
    const QString f = QFileDialog::getOpenFileName(this, tr("Run Batch"), QString(),
                                                   tr("Batch files (*.yaml *.yml)"));
    if (f.isEmpty()) return;
    if (auto* d = findChild<QDockWidget*>("dock.batch")) {
      d->show();
      d->raise();
    }
    batchPanel_->runBatch(f);
  });
  runMenu->addAction(tr("Re-run &Last"), this, [this] {
    if (runner_->last()) runner_->rerun(runner_->last()->record);
  });
  runMenu->addAction(tr("&Trust Project's Programs..."), this, [this] {
    if (!offerTrust())
      QMessageBox::information(this, tr("Programs"),
                               tr("This project runs no programs that are not trusted."));
  });
  runMenu->addSeparator();
  runMenu->addAction(tr("Play / Pause"), QKeySequence(Qt::CTRL | Qt::Key_Space), timeline_,
                     &widgets::Timeline::togglePlay);
  runMenu->addAction(tr("Previous Action"), QKeySequence(Qt::CTRL | Qt::Key_Left), timeline_,
                     &widgets::Timeline::previousAction);
  runMenu->addAction(tr("Next Action"), QKeySequence(Qt::CTRL | Qt::Key_Right), timeline_,
                     &widgets::Timeline::nextAction);

  QMenu* view = menuBar()->addMenu(tr("&View"));
  view->addMenu(panelsMenu_);
  auto* trailAction = view->addAction(tr("End-Effector &Trail"));
  trailAction->setCheckable(true);
  connect(trailAction, &QAction::toggled, this, &MainWindow::setTrailShown);
  darkAction_ = view->addAction(tr("&Dark Theme"));
  darkAction_->setCheckable(true);
  // Only the user's choice in the menu is remembered (not --dark).
  connect(darkAction_, &QAction::triggered, this, [this](bool on) {
    setDarkTheme(on);
    QSettings().setValue("window/dark", on);
  });
  view->addAction(tr("&Reset 3D View"), this, [this] { view_->resetView(); });
  view->addAction(tr("Reset &Layout"), this, &MainWindow::resetLayout)
      ->setObjectName("resetLayout");
  // The 3D view's own keys (F, Space) work while it has the focus; the
  // menu shows them without taking them from the editors.
  view->addAction(tr("&Frame Selected\tF"), this, [this] { view_->frameSelected(); });
  const auto toggle = [this, view](const QString& text, bool on, auto set) {
    QAction* a = view->addAction(text);
    a->setCheckable(true);
    a->setChecked(on);
    connect(a, &QAction::toggled, view_, set);
    return a;
  };
  toggle(tr("F&ollow Robot"), view_->followsRobot(), &widgets::SceneView::setFollowRobot);
  toggle(tr("Fade &Walls in Front of the Robot"), true, &widgets::SceneView::setFadeOccluders);
  toggle(tr("Object &Labels"), view_->labelsShown(), &widgets::SceneView::setLabelsShown);
  toggle(tr("&Collision Geometry"), view_->collisionGeometryShown(),
         &widgets::SceneView::setCollisionGeometryShown);
  toggle(tr("Frame &Axes"), view_->framesShown(), &widgets::SceneView::setFramesShown);

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("&About TASP Studio"), this, [this] {
    QMessageBox::about(this, tr("About TASP Studio"),
                       tr("<b>TASP Studio</b> %1<br>Task and Skill Planning: hierarchical "
                          "planning with black-box robot skills.")
                           .arg(QApplication::applicationVersion()));
  });
}

void MainWindow::setDarkTheme(bool dark) {
  dark_ = dark;
  if (darkAction_ && darkAction_->isChecked() != dark) darkAction_->setChecked(dark);
  QApplication::setStyle(QStyleFactory::create("Fusion"));
  QApplication::setPalette(themePalette(dark ? "dark" : "light"));
  for (auto& [path, e] : editors_)
    if (auto* pe = qobject_cast<widgets::PddlEditor*>(e.data())) pe->setDarkTheme(dark);
}

// ------------------------------------------------------------- documents

void MainWindow::rebuildRecentMenu() {
  recentMenu_->clear();
  const QStringList recent = QSettings().value("recent").toStringList();
  for (const QString& r : recent)
    recentMenu_->addAction(r, this, [this, r] {
      if (maybeSave()) openProject(r);
    });
  recentMenu_->addSeparator();
  auto* clear = recentMenu_->addAction(tr("&Clear"), this, [this] {
    QSettings().remove("recent");
    rebuildRecentMenu();
  });
  clear->setEnabled(!recent.isEmpty());
  if (welcome_) welcome_->setRecent(recent);
}

void MainWindow::addRecent(const QString& path) {
  if (mode_ == Mode::Scripted) return;  // the user's list is not a script's
  QSettings st;
  QStringList recent = st.value("recent").toStringList();
  recent.removeAll(path);
  recent.prepend(path);
  while (recent.size() > kMaxRecent) recent.removeLast();
  st.setValue("recent", recent);
  rebuildRecentMenu();
}

void MainWindow::openDialog() {
  if (!maybeSave()) return;
  // Installed (bin/../share/tasp-studio/projects), the dialog starts among
  // the shipped projects; from a build tree, where Qt chooses.
  QString start;
  const QDir shipped(QApplication::applicationDirPath() + "/../share/tasp-studio/projects");
  if (shipped.exists()) start = shipped.canonicalPath();
  const QString f = QFileDialog::getOpenFileName(
      this, tr("Open Project or Robot"), start,
      tr("TASP projects and robots (*.yaml *.yml *.urdf);;TASP projects (*.yaml *.yml);;"
         "Robots (*.urdf)"));
  if (f.isEmpty()) return;
  if (!f.endsWith(".urdf", Qt::CaseInsensitive)) {
    openProject(f);
    return;
  }
  // A robot: its SRDF and package folders, remembered from the last time.
  if (auto source =
          widgets::RobotSourceForm::ask(this, tr("Open Robot"), widgets::rememberedRobotSource(f)))
    openRobot(*source);
}

scene::PackageResolver MainWindow::packageResolver() const {
  std::vector<std::string> folders;
  for (const QString& f : packagePaths_) folders.push_back(f.toStdString());
  return scene::PackageResolver::fromEnvironment(folders);
}

bool MainWindow::openRobot(const widgets::RobotSource& source) {
  if (!maybeSave()) return false;
  widgets::LoadedRobot robot = widgets::loadRobotSource(source, packageResolver(), meshes_);
  if (robot.scene) widgets::rememberRobotSource(source);
  runner_->cancel();
  ++projectGeneration_;
  closeEditors();
  projectPath_.clear();
  auto shown = std::make_shared<project::LoadedProject>();
  shown->scene = robot.scene;
  shown->diagnostics = std::move(robot.diagnostics);
  loaded_ = shown;
  plan_.reset();
  runLog_.reset();
  timeline_->setPlan(nullptr);
  inspector_->setPlan(nullptr);
  refinements_->setLog(nullptr);
  view_->setScene(loaded_->scene);
  view_->setStory({});
  clearAttempt();
  raiseStartPanel();
  fillProjectTree();
  resetAuthoring();
  refreshProblems();
  updateTitle();
  const auto* r = robot.robot();
  appendLog(r ? tr("opened robot %1 (%2): %3 links, %4 groups; File > New Project from Robot "
                   "makes a project of it")
                    .arg(QString::fromStdString(r->name), source.urdf)
                    .arg(r->model->links().size())
                    .arg(r->groups.size())
              : tr("cannot open robot %1: see Problems").arg(source.urdf));
  return r != nullptr;
}

void MainWindow::newProjectFromRobot() {
  if (!maybeSave()) return;
  widgets::RobotProjectDialog dialog(packageResolver(), meshes_, this);
  const QString last = QSettings().value("robots/lastUrdf").toString();
  if (!last.isEmpty()) dialog.sourceForm()->setSource(widgets::rememberedRobotSource(last));
  if (dialog.exec() == QDialog::Accepted && !dialog.projectFile().isEmpty())
    openProject(dialog.projectFile());
}

std::optional<widgets::RobotSource> MainWindow::shippedRobot() const {
  const scene::PackageResolver packages = packageResolver();
  const auto urdf =
      packages.resolve("package://moveit_resources_panda_description/urdf/panda.urdf", "");
  if (!urdf.ok()) return std::nullopt;
  widgets::RobotSource source;
  source.urdf = QString::fromStdString(urdf.path);
  if (const auto srdf =
          packages.resolve("package://moveit_resources_panda_moveit_config/config/panda.srdf", "");
      srdf.ok())
    source.srdf = QString::fromStdString(srdf.path);
  return source;
}

void MainWindow::newProject() {
  if (!maybeSave()) return;
  // The same dialog as New Project from Robot, started on the Panda shipped
  // in projects/models (another URDF can be picked in it): what it writes
  // loads and plans (project::writeRobotProject: a table, a box on it, a
  // Pick skill, domain and problem).
  widgets::RobotProjectDialog dialog(packageResolver(), meshes_, this);
  dialog.setWindowTitle(tr("New Project"));
  if (const auto source = shippedRobot()) {
    dialog.sourceForm()->setSource(*source);
    dialog.loadRobot();
  }
  if (dialog.exec() == QDialog::Accepted && !dialog.projectFile().isEmpty())
    openProject(dialog.projectFile());
}

QsciScintilla* MainWindow::editorFor(const QString& path) const {
  auto it = editors_.find(absolute(path));
  return it == editors_.end() ? nullptr : it->second.data();
}

widgets::PddlEditor* MainWindow::domainEditor() const {
  if (!loaded_ || !loaded_->project) return nullptr;
  return qobject_cast<widgets::PddlEditor*>(
      editorFor(QString::fromStdString(loaded_->project->resolve(loaded_->project->domainFile))));
}

widgets::PddlEditor* MainWindow::problemEditor() const {
  if (!loaded_ || !loaded_->project) return nullptr;
  return qobject_cast<widgets::PddlEditor*>(
      editorFor(QString::fromStdString(loaded_->project->resolve(loaded_->project->problemFile))));
}

QsciScintilla* MainWindow::openEditor(const QString& pathIn) {
  const QString path = absolute(pathIn);
  if (auto* e = editorFor(path)) return e;
  // A FIFO or a device named by a project would stall the window (or fill
  // the memory); the loader refused it already, the editor does too.
  if (const std::string why = tasp::notARegularFile(path.toStdString()); !why.empty()) {
    appendLog(tr("cannot open %1: it %2").arg(path, QString::fromStdString(why)));
    return nullptr;
  }
  if (QFileInfo(path).size() > (qint64{16} << 20)) {
    appendLog(tr("cannot open %1: it is over the 16 MiB limit").arg(path));
    return nullptr;
  }
  QsciScintilla* editor = nullptr;
  if (path.endsWith(".pddl", Qt::CaseInsensitive)) {
    auto* pe = new widgets::PddlEditor(tabs_);
    QString error;
    if (!pe->loadFile(path, &error)) {
      delete pe;
      appendLog(tr("cannot open %1: %2").arg(path, error));
      return nullptr;
    }
    pe->setDarkTheme(dark_);
    connect(pe, &widgets::PddlEditor::diagnosticsChanged, this, &MainWindow::refreshProblems);
    connect(pe, &widgets::PddlEditor::definitionRequested, this,
            [this](const QString& file, int line, int col) { jumpTo(file, line, col); });
    editor = pe;
  } else {
    bool ok = false;
    const QString text = readAll(path, &ok);
    if (!ok) {
      appendLog(tr("cannot open %1").arg(path));
      return nullptr;
    }
    editor = new QsciScintilla(tabs_);
    auto* lexer = new QsciLexerYAML(editor);
    QFont mono("Monospace");
    mono.setStyleHint(QFont::TypeWriter);
    lexer->setDefaultFont(mono);
    lexer->setFont(mono);
    editor->setLexer(lexer);
    editor->setMarginLineNumbers(0, true);
    editor->setMarginWidth(0, "00000");
    editor->setText(text);
    editor->setModified(false);
    editor->SendScintilla(QsciScintilla::SCI_EMPTYUNDOBUFFER);
  }
  editor->setObjectName(path);
  editors_[path] = editor;
  diskWatch_->remember(path);
  const int tab = tabs_->addTab(editor, QFileInfo(path).fileName());
  tabs_->setTabToolTip(tab, path);
  connect(editor, &QsciScintilla::modificationChanged, this, [this, editor](bool modified) {
    const int i = tabs_->indexOf(editor);
    if (i >= 0)
      tabs_->setTabText(i, QFileInfo(editor->objectName()).fileName() + (modified ? " *" : ""));
    updateTitle();
  });
  // The problem is checked against the domain as it is in its editor.
  if (auto* pe = qobject_cast<widgets::PddlEditor*>(editor)) {
    auto* dom = domainEditor();
    auto* prob = problemEditor();
    if (pe == prob && dom) {
      prob->setDomainText(dom->text(), dom->fileName());
      prob->checkNow();
    }
    if (pe == dom && prob) {
      prob->setDomainText(dom->text(), dom->fileName());
      prob->checkNow();
    }
    if (pe == dom)
      connect(dom, &QsciScintilla::textChanged, this, [this] {
        auto* d = domainEditor();
        auto* p = problemEditor();
        if (d && p) p->setDomainText(d->text(), d->fileName());
      });
  }
  return editor;
}

void MainWindow::closeEditors() {
  for (auto& [path, e] : editors_)
    if (e) {
      tabs_->removeTab(tabs_->indexOf(e));
      e->deleteLater();
    }
  editors_.clear();
  diskWatch_->clear();
}

bool MainWindow::openProject(const QString& pathIn) {
  const QString path =
      absolute(QString::fromStdString(project::projectFilePath(pathIn.toStdString())));
  if (!QFileInfo::exists(path)) {
    warn(tr("Open Project"), tr("%1 does not exist.").arg(path));
    return false;
  }
  runner_->cancel();
  ++projectGeneration_;  // a run still finishing belongs to the project closed here
  closeEditors();
  projectPath_ = path;
  loaded_ = std::make_shared<project::LoadedProject>(
      project::loadProject(path.toStdString(), meshes_, packageResolver()));
  plan_.reset();
  runLog_.reset();
  verification_.reset();
  timeline_->setPlan(nullptr);
  inspector_->setPlan(nullptr);
  refinements_->setLog(nullptr);
  // A project file that does not load has no settings: defaults until its
  // text loads (reloadEditedDocuments, run), never the previous project's.
  settings_ = loaded_->project ? loaded_->project->planner : project::PlannerSettings{};
  settingsUndo_->clear();
  refreshSettingsForm();
  // Every file of the project in an editor, even when it has errors.
  openEditor(path);
  if (loaded_->project) {
    const auto& p = *loaded_->project;
    openEditor(QString::fromStdString(p.resolve(p.domainFile)));
    openEditor(QString::fromStdString(p.resolve(p.problemFile)));
    openEditor(QString::fromStdString(p.resolve(p.sceneFile)));
  }
  if (auto* d = domainEditor()) tabs_->setCurrentWidget(d);
  view_->setScene(loaded_->scene);
  view_->setStory(widgets::storyOf(*loaded_));  // frames the robot and the goal
  view_->setHighlighted({});
  clearAttempt();
  raiseStartPanel();
  fillProjectTree();
  resetAuthoring();
  refreshProblems();
  addRecent(path);
  updateTitle();
  appendLog(loaded_->ok() ? tr("opened %1").arg(path)
                          : tr("opened %1 with %2 error(s): see Problems")
                                .arg(path)
                                .arg(loaded_->diagnostics.errorCount()));
  offerRecovery();
  if (trustPrompt_) QTimer::singleShot(0, this, [this] { offerTrust(); });
  return true;
}

QMessageBox* MainWindow::offerTrust() {
  if (!loaded_ || !loaded_->project) return nullptr;
  const std::string trustFile = project::trustFilePath();
  const auto refused =
      project::untrusted(project::programsOf(*loaded_->project), project::readTrustFile(trustFile));
  if (refused.empty()) return nullptr;
  QString lines;
  for (const auto& u : refused)
    lines += QString::fromStdString(u.commandLine) + "    (skill " +
             QString::fromStdString(u.skill) + ")\n";
  // Non-modal: the project stays open to read; nothing runs meanwhile.
  auto* box = new QMessageBox(QMessageBox::Question, tr("Trust this project's programs?"),
                              tr("This project runs programs on your computer when it is "
                                 "executed (tasp execute). Trust them only if you trust where "
                                 "the project comes from."),
                              QMessageBox::NoButton, this);
  box->setObjectName("dialog.trust-programs");
  box->setInformativeText(tr("Command lines:\n%1\nTrusted command lines are kept in %2.")
                              .arg(lines, QString::fromStdString(trustFile)));
  auto* trust = box->addButton(tr("Trust"), QMessageBox::AcceptRole);
  trust->setObjectName("button.trust");
  box->addButton(tr("Not Now"), QMessageBox::RejectRole);
  box->setWindowModality(Qt::NonModal);
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->setAttribute(Qt::WA_ShowWithoutActivating);
  connect(box, &QMessageBox::buttonClicked, this, [this, trust, refused, trustFile](auto* b) {
    if (b != trust) return;
    const std::string error = project::addToTrustFile(trustFile, refused);
    appendLog(error.empty()
                  ? tr("trusted %1 program(s) in %2")
                        .arg(refused.size())
                        .arg(QString::fromStdString(trustFile))
                  : tr("cannot trust the programs: %1").arg(QString::fromStdString(error)));
  });
  box->show();
  return box;
}

void MainWindow::fillProjectTree() {
  projectTree_->clear();
  if (!loaded_) return;
  auto* files = new QTreeWidgetItem(projectTree_, {tr("Files")});
  auto addFile = [&](const QString& label, const std::string& rel) {
    if (!loaded_->project) return;
    auto* i = new QTreeWidgetItem(files, {label + ": " + QString::fromStdString(rel)});
    i->setData(0, Qt::UserRole, QString::fromStdString(loaded_->project->resolve(rel)));
  };
  auto* pi =
      new QTreeWidgetItem(files, {tr("project: %1").arg(QFileInfo(projectPath_).fileName())});
  pi->setData(0, Qt::UserRole, projectPath_);
  if (loaded_->project) {
    addFile(tr("domain"), loaded_->project->domainFile);
    addFile(tr("problem"), loaded_->project->problemFile);
    addFile(tr("scene"), loaded_->project->sceneFile);
    auto* skills = new QTreeWidgetItem(projectTree_, {tr("Skills")});
    for (const auto& s : loaded_->project->skills) {
      auto* i = new QTreeWidgetItem(
          skills, {QString::fromStdString(s.name + "  (" + s.skillClass + ", " + s.action + ")")});
      i->setToolTip(0, QString::fromStdString("action " + s.action));
    }
    skills->setExpanded(true);
  }
  if (loaded_->scene) {
    auto* robots = new QTreeWidgetItem(projectTree_, {tr("Robots and furniture")});
    for (const auto& r : loaded_->scene->robots) {
      auto* ri = new QTreeWidgetItem(robots, {QString::fromStdString(r.name)});
      ri->setData(0, Qt::UserRole + 1, QString::fromStdString(r.name));
      for (const auto& l : r.model->links()) {
        auto* li = new QTreeWidgetItem(ri, {QString::fromStdString(l.name)});
        li->setData(0, Qt::UserRole + 1, QString::fromStdString(r.name + "/" + l.name));
      }
    }
    robots->setExpanded(true);
    auto* objects = new QTreeWidgetItem(projectTree_, {tr("Objects")});
    for (const auto& o : loaded_->scene->objects) {
      auto* oi = new QTreeWidgetItem(objects, {QString::fromStdString(o.name)});
      oi->setData(0, Qt::UserRole + 1, QString::fromStdString(o.name));
    }
    objects->setExpanded(true);
  }
  files->setExpanded(true);
}

bool MainWindow::saveCurrent() {
  auto* e = qobject_cast<QsciScintilla*>(tabs_->currentWidget());
  if (!e) return false;
  const QString path = e->objectName();
  if (!mayOverwrite(path)) return false;
  if (auto* pe = qobject_cast<widgets::PddlEditor*>(e)) {
    QString error;
    if (!pe->saveFile(path, &error)) {
      warn(tr("Save"), tr("Cannot write %1: %2").arg(path, error));
      return false;
    }
  } else if (!writeAll(path, e->text())) {
    warn(tr("Save"), tr("Cannot write %1").arg(path));
    return false;
  } else {
    e->setModified(false);
  }
  QFile::remove(autosavePath(path));
  diskWatch_->remember(path);
  statusBar()->showMessage(tr("Saved %1").arg(path), 3000);
  return true;
}

bool MainWindow::saveCurrentAs() {
  auto* e = qobject_cast<QsciScintilla*>(tabs_->currentWidget());
  if (!e) return false;
  const QString f = QFileDialog::getSaveFileName(this, tr("Save As"), e->objectName());
  return !f.isEmpty() && saveAs(e->objectName(), f);
}

bool MainWindow::saveAs(const QString& documentPath, const QString& newPath) {
  QsciScintilla* e = editorFor(documentPath);
  if (!e) return false;
  const QString f = absolute(newPath);
  if (!writeAll(f, e->text())) {
    warn(tr("Save As"), tr("Cannot write %1").arg(f));
    return false;
  }
  // The document now is the new file; the old one stays as it was on disk.
  diskWatch_->forget(e->objectName());
  editors_.erase(e->objectName());
  diskWatch_->remember(f);
  e->setObjectName(f);
  editors_[f] = e;
  if (auto* pe = qobject_cast<widgets::PddlEditor*>(e)) pe->setFileName(f);
  e->setModified(false);
  tabs_->setTabText(tabs_->indexOf(e), QFileInfo(f).fileName());
  tabs_->setTabToolTip(tabs_->indexOf(e), f);
  repointProject(absolute(documentPath), f);
  return true;
}

void MainWindow::repointProject(const QString& from, const QString& to) {
  if (from == projectPath_) {
    // The project is the new file from now on: the next run loads it, and
    // its relative file names are read from its folder.
    projectPath_ = to;
    addRecent(to);
    updateTitle();
    appendLog(tr("the project is now %1").arg(to));
    if (QFileInfo(from).absolutePath() != QFileInfo(to).absolutePath())
      appendLog(tr("its domain, problem and scene are now looked for beside %1").arg(to));
    return;
  }
  // A file the project names: the project file names the new one (one undo
  // step of its editor), so the next run reads what was just saved.
  if (!loaded_ || !loaded_->project) return;
  const auto& p = *loaded_->project;
  const std::pair<const char*, std::string> named[] = {
      {"domain", p.domainFile}, {"problem", p.problemFile}, {"scene", p.sceneFile}};
  for (const auto& [key, file] : named) {
    if (absolute(QString::fromStdString(p.resolve(file))) != from) continue;
    const QString rel = QFileInfo(projectPath_).dir().relativeFilePath(to);
    applyDocumentEdit(projectPath_, widgets::DocumentEdit{{std::string(key)},
                                                          project::yamlString(rel.toStdString()),
                                                          false,
                                                          tr("%1: %2").arg(QString(key), rel)});
    return;
  }
}

bool MainWindow::saveAll() {
  bool ok = true;
  for (auto& [path, ptr] : editors_) {
    QsciScintilla* e = ptr.data();
    if (!e || !e->isModified()) continue;
    if (!mayOverwrite(path)) {
      appendLog(tr("not saved: %1 was changed on disk").arg(path));
      ok = false;
      continue;
    }
    bool saved = false;
    if (auto* pe = qobject_cast<widgets::PddlEditor*>(e))
      saved = pe->saveFile(path);
    else if ((saved = writeAll(path, e->text())))
      e->setModified(false);
    if (saved) {
      QFile::remove(autosavePath(path));
      diskWatch_->remember(path);
    }
    ok = ok && saved;
    if (!saved) appendLog(tr("cannot write %1").arg(path));
  }
  return ok;
}

bool MainWindow::mayOverwrite(const QString& path) {
  if (!diskWatch_->changedOnDisk(path)) return true;
  const QString what =
      tr("%1 was changed on disk by another program since TASP Studio read it.").arg(path);
  if (mode_ == Mode::Scripted) {
    warn(tr("Save"), what + tr(" Not overwritten."));
    return false;
  }
  QMessageBox box(QMessageBox::Warning, tr("File changed on disk"),
                  what + tr("\n\nOverwrite it with the editor's text?"), QMessageBox::NoButton,
                  this);
  auto* overwrite = box.addButton(tr("Overwrite"), QMessageBox::AcceptRole);
  box.addButton(QMessageBox::Cancel);
  box.setDefaultButton(QMessageBox::Cancel);
  box.exec();
  return box.clickedButton() == overwrite;
}

bool MainWindow::maybeSave() {
  if (mode_ == Mode::Scripted) return true;  // a script edits nothing and is asked nothing
  QStringList dirty;
  for (auto& [path, e] : editors_)
    if (e && e->isModified()) dirty << QFileInfo(path).fileName();
  if (dirty.isEmpty()) return true;
  const auto answer = QMessageBox::question(
      this, tr("Unsaved changes"),
      tr("These documents have unsaved changes:\n%1\n\nSave them?").arg(dirty.join("\n")),
      QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
  if (answer == QMessageBox::Cancel) return false;
  if (answer == QMessageBox::Save) return saveAll();
  // Discarded on purpose: the autosaved copies go too.
  for (auto& [path, e] : editors_)
    if (e && e->isModified()) QFile::remove(autosavePath(path));
  return true;
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (!maybeSave()) {
    event->ignore();
    return;
  }
  runner_->cancel();
  if (mode_ == Mode::Interactive) {
    QSettings st;
    st.setValue("window/geometry", saveGeometry());
    st.setValue("window/state", saveState());
  }
  event->accept();
}

void MainWindow::autosave() {
  if (mode_ == Mode::Scripted) return;
  for (auto& [path, e] : editors_) {
    if (!e) continue;
    const QString copy = autosavePath(path);
    // Nothing unsaved (never edited, or undone back to the saved text): no
    // copy, else the next start would offer it as work a crash lost.
    if (!e->isModified() || e->text() == readAll(path)) {
      if (QFile::exists(copy)) QFile::remove(copy);
      continue;
    }
    writeAll(copy, e->text());
  }
}

void MainWindow::offerRecovery() {
  // A scripted run neither offers nor deletes them: they are the next
  // interactive session's to offer.
  if (mode_ == Mode::Scripted) return;
  // Autosaved copies newer than their file and different from it are work a
  // crash would have lost: offer them back (the environment variable lets
  // scripts and tests answer without a dialog).
  QStringList found;
  for (auto& [path, e] : editors_) {
    const QString a = autosavePath(path);
    if (!e || !QFileInfo::exists(a)) continue;
    if (readAll(a) == e->text()) {
      QFile::remove(a);
      continue;
    }
    found << path;
  }
  if (found.isEmpty()) return;
  const QByteArray policy = qgetenv("TASP_STUDIO_RECOVER");
  bool recover = policy == "yes";
  if (policy.isEmpty())
    recover = QMessageBox::question(
                  this, tr("Recover unsaved work"),
                  tr("TASP Studio did not close cleanly. Recover the unsaved changes to:\n%1?")
                      .arg(found.join("\n"))) == QMessageBox::Yes;
  for (const QString& path : found) {
    auto* e = editorFor(path);
    if (recover) {
      e->selectAll();
      e->replaceSelectedText(readAll(autosavePath(path)));  // undoable, marks modified
      appendLog(tr("recovered unsaved changes to %1").arg(path));
    } else {
      QFile::remove(autosavePath(path));
    }
  }
}

void MainWindow::updateTitle() {
  bool dirty = false;
  for (auto& [path, e] : editors_) dirty = dirty || (e && e->isModified());
  setWindowModified(dirty);
  setWindowTitle((projectPath_.isEmpty()
                      ? QString("TASP Studio")
                      : QFileInfo(projectPath_).dir().dirName() + "/" +
                            QFileInfo(projectPath_).fileName() + "[*] - TASP Studio"));
}

void MainWindow::warn(const QString& title, const QString& text) {
  if (mode_ == Mode::Scripted) {
    std::fprintf(stderr, "tasp-studio: %s: %s\n", title.toLocal8Bit().constData(),
                 text.toLocal8Bit().constData());
    return;
  }
  QMessageBox::warning(this, title, text);
}

QString MainWindow::runStatus() const { return statusRun_->text(); }

void MainWindow::appendLog(const QString& line) {
  log_->appendPlainText(QDateTime::currentDateTime().toString("hh:mm:ss ") + line);
}

// -------------------------------------------------------------- problems

void MainWindow::refreshProblems() {
  problems_->clearEntries();
  problems_->setProjectFolder(projectPath_.isEmpty() ? QString()
                                                     : QFileInfo(projectPath_).absolutePath());
  auto add = [&](const QString& sev, const QString& file, int line, int col, const QString& msg) {
    problems_->add(sev, file, line, col, msg);
  };
  // Live diagnostics of the PDDL editors replace the loader's for their files.
  QStringList live;
  for (auto& [path, e] : editors_)
    if (auto* pe = qobject_cast<widgets::PddlEditor*>(e.data())) {
      live << path;
      for (const auto& d : pe->diagnostics()) add(d.severity, path, d.line, d.col, d.message);
    }
  if (loaded_)
    for (const Diagnostic& d : loaded_->diagnostics.all()) {
      const QString file = absolute(QString::fromStdString(d.file));
      if (live.contains(file)) continue;
      add(severityName(d.severity), file, static_cast<int>(d.range.begin.line),
          static_cast<int>(d.range.begin.col), QString::fromStdString(d.message));
    }
  // The last plan, as the independent verifier judged it (tasp verify).
  if (verification_) {
    if (verification_->valid)
      add("note", "plan", 0, 0,
          tr("tasp verify: the plan is valid (%1 segments, %2 states at resolution %3)")
              .arg(verification_->segmentsChecked)
              .arg(verification_->statesChecked)
              .arg(verification_->resolution));
    for (const auto& f : verification_->failures)
      add("error", "plan", 0, 0,
          QString::fromStdString("tasp verify: " + verify::formatFailure(f)));
  }
}

QStringList MainWindow::problemLines() const { return problems_->lines(); }

void MainWindow::jumpTo(const QString& file, int line, int col) {
  if (file.isEmpty()) return;
  auto* e = openEditor(file);
  if (!e) return;
  tabs_->setCurrentWidget(e);
  if (auto* dockW = panelDock("editors")) dockW->raise();
  if (auto* pe = qobject_cast<widgets::PddlEditor*>(e))
    pe->goTo(std::max(1, line), std::max(1, col));
  else
    e->setCursorPosition(std::max(0, line - 1), std::max(0, col - 1));
  e->setFocus();
}

// -------------------------------------------------------------- settings

void MainWindow::buildSettingsForm() {
  for (const auto& o : project::plannerOptions()) {
    QWidget* w = nullptr;
    const std::string key = o.key;
    auto commit = [this, key](const std::string& value) {
      if (project::optionValue(settings_, key) == value) return;
      if (auto err = setSetting(key, value)) {
        statusBar()->showMessage(QString::fromStdString(*err), 5000);
        refreshSettingsForm();
      }
    };
    switch (o.kind) {
      case project::PlannerOption::Kind::Boolean: {
        auto* c = new QCheckBox(settingsPanel_);
        connect(c, &QCheckBox::toggled, this, [commit](bool on) { commit(on ? "true" : "false"); });
        w = c;
        break;
      }
      case project::PlannerOption::Kind::Choice: {
        auto* c = new QComboBox(settingsPanel_);
        const auto names =
            o.choicesOf == "task_planners" ? symbolic::plannerNames() : motion::plannerNames();
        for (const auto& n : names) c->addItem(QString::fromStdString(n));
        connect(c, &QComboBox::textActivated, this,
                [commit](const QString& t) { commit(t.toStdString()); });
        w = c;
        break;
      }
      case project::PlannerOption::Kind::Integer:
      case project::PlannerOption::Kind::Number: {
        // A line edit with the option's own validation: 64-bit seeds do not
        // fit a QSpinBox, and one rule (setOptionValue) judges every value.
        auto* e = new QLineEdit(settingsPanel_);
        connect(e, &QLineEdit::editingFinished, this,
                [commit, e] { commit(e->text().trimmed().toStdString()); });
        w = e;
        break;
      }
    }
    w->setObjectName(QString::fromStdString("setting." + o.key));
    w->setToolTip(QString::fromStdString(o.help));
    settingsForm_->addRow(QString::fromStdString(o.label), w);
  }
}

void MainWindow::refreshSettingsForm() {
  for (const auto& o : project::plannerOptions()) {
    auto* w = settingsPanel_->findChild<QWidget*>(QString::fromStdString("setting." + o.key));
    const QString v = QString::fromStdString(project::optionValue(settings_, o.key));
    const QSignalBlocker block(w);
    if (auto* c = qobject_cast<QCheckBox*>(w)) c->setChecked(v == "true");
    if (auto* c = qobject_cast<QComboBox*>(w)) {
      if (c->findText(v) < 0) c->addItem(v);
      c->setCurrentText(v);
    }
    if (auto* e = qobject_cast<QLineEdit*>(w)) e->setText(v);
  }
}

std::optional<std::string> MainWindow::setSetting(const std::string& key,
                                                  const std::string& value) {
  project::PlannerSettings probe = settings_;
  if (auto err = project::setOptionValue(probe, key, value)) return err;
  // The value goes into the project file's text: refused when that text
  // cannot take it (not YAML, or the planner section written in a way
  // yaml_edit cannot delimit), so the form never holds a setting the file
  // does not.
  QsciScintilla* e = editorFor(projectPath_);
  if (!e) return "no project file is open";
  const std::string yamlValue = plannerYamlValue(key, value);
  const QByteArray text = e->text().toUtf8();
  const auto r = project::replaceYamlValue(
      std::string_view(text.constData(), static_cast<std::size_t>(text.size())),
      {std::string("planner"), key}, yamlValue, true);
  if (!r.ok()) return "cannot write planner." + key + " into the project file: " + r.error;
  settingsUndo_->push(new SettingCommand(
      key, project::optionValue(settings_, key), value,
      [this](const std::string& k, const std::string& v) {
        project::setOptionValue(settings_, k, v);
        applyDocumentEdit(
            projectPath_,
            widgets::DocumentEdit{
                {std::string("planner"), k},
                plannerYamlValue(k, v),
                true,
                tr("set %1 to %2").arg(QString::fromStdString(k), QString::fromStdString(v))});
        refreshSettingsForm();
      }));
  return std::nullopt;
}

// ------------------------------------------------------------------- run

bool MainWindow::run() {
  if (runner_->running() || projectPath_.isEmpty()) return false;
  if (!saveAll()) {
    statusRun_->setText(tr("Not run: a document could not be saved"));
    return false;
  }
  auto fresh = std::make_shared<project::LoadedProject>(
      project::loadProject(projectPath_.toStdString(), meshes_, packageResolver()));
  loaded_ = fresh;
  refreshProblems();
  if (!fresh->ok()) {
    statusRun_->setText(tr("Not run: the project has %1 error(s), see Problems")
                            .arg(fresh->diagnostics.errorCount()));
    appendLog(QString::fromStdString(fresh->diagnostics.formatAll()).trimmed());
    if (auto* d = findChild<QDockWidget*>("dock.problems")) d->raise();
    return false;
  }
  // F5 plans exactly what the files say: the settings are the saved
  // project file's, whatever the form showed before.
  settings_ = fresh->project->planner;
  refreshSettingsForm();
  if (view_->scene() != fresh->scene) view_->setScene(fresh->scene);
  clearAttempt();  // a new run: the last one's attempt is not current
  // An edited goal is framed; the camera stays while the story does.
  if (auto story = widgets::storyOf(*fresh); story != view_->story()) view_->setStory(story);
  runAction_->setEnabled(false);
  cancelAction_->setEnabled(true);
  appendLog(tr("run: %1, seed %2").arg(projectPath_).arg(settings_.seed));
  return runner_->start(fresh, settings_);
}

void MainWindow::cancelRun() { runner_->cancel(); }

void MainWindow::onProgress(const widgets::RunProgress& p) {
  statusRun_->setText(tr("%1 | task plans %2 | refined %3 | failures %4 | learned %5 | %6 s")
                          .arg(p.phase)
                          .arg(p.taskPlans)
                          .arg(p.actionsRefined)
                          .arg(p.failures)
                          .arg(p.learned)
                          .arg(p.elapsed, 0, 'f', 1));
}

void MainWindow::onRunFinished(const widgets::RunOutcome& outcome) {
  runAction_->setEnabled(true);
  cancelAction_->setEnabled(false);
  if (runGeneration_ != projectGeneration_) {
    appendLog(tr("run %1 ended after its project was closed: its results are dropped")
                  .arg(outcome.record.number));
    statusRun_->clear();
    return;
  }
  runHistory_->add(outcome, projectPath_);
  showRun(outcome);
  Q_EMIT runFinished(outcome.result->plan.has_value());
}

bool MainWindow::openRun(int index) {
  if (index < 0 || index >= runHistory_->count()) return false;
  const auto& entry = runHistory_->entry(index);
  // A run of another project: that project first (its files in the
  // editors), then the run's plan on it.
  if (entry.projectFile != projectPath_ && !openProject(entry.projectFile)) return false;
  showRun(entry.outcome);
  statusBar()->showMessage(tr("Showing run %1").arg(entry.outcome.record.number), 5000);
  return true;
}

void MainWindow::showRun(const widgets::RunOutcome& outcome) {
  const auto& r = *outcome.result;
  runLog_ = std::make_shared<const tamp::RefinementLog>(r.log);
  verification_ = outcome.verification;
  refreshProblems();
  refinements_->setLog(runLog_);
  if (r.plan) {
    plan_ = std::make_shared<const tamp::RefinedPlan>(*r.plan);
    timeline_->setPlan(plan_);
    inspector_->setPlan(plan_);
    appendLog(tr("solved: %1 actions, %2 s of motion, in %3 s")
                  .arg(plan_->actions.size())
                  .arg(plan_->duration, 0, 'f', 1)
                  .arg(outcome.seconds, 0, 'f', 2));
    statusRun_->setText(tr("Solved: %1 actions (run %2, seed %3, %4 s)")
                            .arg(plan_->actions.size())
                            .arg(outcome.record.number)
                            .arg(outcome.record.settings.seed)
                            .arg(outcome.seconds, 0, 'f', 2));
  } else {
    // No plan: the previous run's is not current any more, so it is not
    // shown as if it were (the timeline, the state panel, the 3D view).
    plan_.reset();
    timeline_->setPlan(nullptr);
    inspector_->setPlan(nullptr);
    trailAction_ = -1;
    view_->setTrail({});
    if (loaded_ && loaded_->scene) view_->setState(scene::SceneState(loaded_->scene));
    appendLog(tr("%1: %2").arg(tamp::toString(r.status), QString::fromStdString(r.reason)));
    statusRun_->setText(
        tr("%1: %2").arg(tamp::toString(r.status), QString::fromStdString(r.reason).left(160)));
    if (auto* d = findChild<QDockWidget*>("dock.refinement")) d->raise();
    refinements_->selectFirstFailure();
  }
}

void MainWindow::clearAttempt() {
  // The banner's Clear hides the banner before it says so: the flag counts.
  const bool shown = attemptShown_ || !view_->banner().isEmpty();
  attemptShown_ = false;
  if (!shown) return;
  view_->setBanner({});
  view_->setHighlighted({});
}

void MainWindow::onTime(double t) {
  // Scrubbing or playing leaves the attempt: the plan is shown again.
  if (attemptShown_ && !movingToAttempt_) clearAttempt();
  if (!plan_) return;
  if (auto w = tamp::worldAt(*plan_, t)) view_->setState(*w);
  const int a = timeline_->currentAction();
  if (trail_ && a != trailAction_) {
    trailAction_ = a;
    view_->setTrail(trailOf(a));
  }
}

void MainWindow::setTrailShown(bool on) {
  trail_ = on;
  trailAction_ = -1;
  if (!on) view_->setTrail({});
  onTime(timeline_->time());
}

std::vector<std::array<double, 3>> MainWindow::trailOf(int action) const {
  std::vector<std::array<double, 3>> out;
  if (!plan_ || !loaded_ || !loaded_->project || action < 0 ||
      static_cast<std::size_t>(action) >= plan_->actions.size())
    return out;
  const auto& a = plan_->actions[static_cast<std::size_t>(action)];
  const int robot = plan_->robot;
  const auto& inst = plan_->scene->robots[static_cast<std::size_t>(robot)];
  // The skill's end effector; else the one of the group its segments move.
  const scene::EndEffector* ee = nullptr;
  if (const auto* spec = loaded_->project->findSkillForAction(a.action)) {
    const auto binding = skills::bindArguments(*spec, a.args);
    for (const auto* env :
         {spec->initiation.endEffector ? &*spec->initiation.endEffector : nullptr,
          spec->termination.endEffector ? &*spec->termination.endEffector : nullptr})
      if (env && !ee) ee = inst.findEndEffector(skills::endEffectorName(env->endEffector, binding));
  }
  for (const auto& s : a.segments)
    if (!ee && !s.base)
      for (const auto& e : inst.endEffectors)
        if (e.group == s.group) ee = &e;
  if (!ee) return out;
  const double d = a.end - a.start;
  const int n = std::clamp(static_cast<int>(d / 0.05), 2, 400);
  for (int i = 0; i <= n; ++i) {
    const auto w = tamp::worldAt(*plan_, a.start + d * i / n);
    if (!w) return {};
    const auto p = (w->linkPose(robot, ee->link) * ee->tip).translation;
    out.push_back({p.x, p.y, p.z});
  }
  return out;
}

FrameExporter* MainWindow::startFrameExport(const QString& dir, double t0, double t1, double fps,
                                            bool viewOnly, const QString& video, QString* error) {
  if (!plan_) {
    if (error) *error = tr("no plan to export");
    return nullptr;
  }
  timeline_->pause();
  auto* exporter = new FrameExporter(
      [this, viewOnly](double t) {
        timeline_->setTime(t);
        return viewOnly ? view_->grab() : grab().toImage();
      },
      this);
  FrameExporter::Job job;
  job.dir = dir;
  job.t0 = std::clamp(t0, 0.0, plan_->duration);
  job.t1 = std::clamp(t1, job.t0, plan_->duration);
  job.fps = fps;
  job.video = video;
  if (!exporter->start(job, error)) {
    delete exporter;
    return nullptr;
  }
  connect(exporter, &FrameExporter::finished, exporter, &QObject::deleteLater);
  return exporter;
}

int MainWindow::exportFrames(const QString& dir, double t0, double t1, double fps, bool viewOnly,
                             const QString& video, QString* error) {
  auto* exporter = startFrameExport(dir, t0, t1, fps, viewOnly, video, error);
  if (!exporter) return -1;
  QEventLoop loop;
  int frames = 0;
  QString why;
  connect(exporter, &FrameExporter::finished, &loop, [&](int n, bool, const QString& e) {
    frames = n;
    why = e;
    loop.quit();
  });
  loop.exec();
  if (!why.isEmpty()) {
    if (error) *error = why;
    return -1;
  }
  return frames;
}

void MainWindow::showAttempt(int index) {
  if (!runLog_ || index < 0 || static_cast<std::size_t>(index) >= runLog_->attempts.size()) return;
  const auto& a = runLog_->attempts[static_cast<std::size_t>(index)];
  // The world where the attempt started: the plan's, when the step is part
  // of it, else the scene's initial placement.
  std::optional<scene::SceneState> world;
  if (plan_ && a.step >= 0 && static_cast<std::size_t>(a.step) < plan_->actions.size())
    world = tamp::worldAt(*plan_, plan_->actions[static_cast<std::size_t>(a.step)].start);
  if (!world && loaded_->scene) world = scene::SceneState(loaded_->scene);
  const int robot = loaded_->scene && loaded_->project
                        ? loaded_->scene->findRobot(loaded_->project->robot).value_or(-1)
                        : -1;
  // The timeline moves to the attempt's step (which shows the plan's world
  // there); the attempt's own world is put over it below.
  if (plan_ && a.step >= 0 && static_cast<std::size_t>(a.step) < plan_->actions.size()) {
    movingToAttempt_ = true;
    timeline_->setAction(a.step);
    movingToAttempt_ = false;
  }
  view_->setBanner(tr("Viewing attempt: %1 step %2, %3 sample %4 (%5)")
                       .arg(QString::fromStdString(a.action))
                       .arg(a.step + 1)
                       .arg(QString::fromStdString(a.skill))
                       .arg(a.attempt.sample + 1)
                       .arg(a.attempt.success ? tr("ok") : tr("failed")));
  attemptShown_ = true;
  const auto& q = a.attempt.configuration;
  if (world && robot >= 0) {
    const auto& inst = loaded_->scene->robots[static_cast<std::size_t>(robot)];
    if (inst.mobile && q.size() == 3)
      world->setBasePose(
          robot, scene::Transform::planar(q[0], q[1], q[2], world->basePose(robot).translation.z));
    else if (q.size() == world->configuration(robot).size())
      world->setConfiguration(robot, q);
  }
  if (world) view_->setState(*world);
  std::vector<std::string> parts;
  for (const auto& c : a.attempt.contacts.contacts) {
    parts.push_back(c.firstName);
    parts.push_back(c.secondName);
  }
  view_->setHighlighted(parts);
  // Frame what collided and the robot, wherever the sample put them (the
  // default view of a big scene may have a wall in front of it).
  if (!parts.empty()) {
    std::vector<std::string> focus = parts;
    if (robot >= 0) focus.push_back(loaded_->scene->robots[static_cast<std::size_t>(robot)].name);
    view_->focusOn(focus, true);
  }

  QString html =
      QString("<b>%1</b> step %2, %3 sample %4: <b>%5</b>")
          .arg(QString::fromStdString(a.action).toHtmlEscaped())
          .arg(a.step + 1)
          .arg(QString::fromStdString(a.skill).toHtmlEscaped())
          .arg(a.attempt.sample + 1)
          .arg(a.attempt.success
                   ? tr("ok")
                   : QString::fromStdString(std::string(skills::toString(a.attempt.stage)) + " " +
                                            skills::toString(a.attempt.check)));
  html += "<br>" + QString::fromStdString(a.attempt.message).toHtmlEscaped();
  for (const auto& l : runLog_->learned)
    if (l.taskPlan == a.taskPlan && l.step == a.step)
      html += "<br>" + tr("Learned <b>%1</b>: %2")
                           .arg(QString::fromStdString(l.fact).toHtmlEscaped(),
                                QString::fromStdString(l.because).toHtmlEscaped());
  // A link to the PDDL action it refines.
  if (loaded_->domain) {
    const QString name = QString::fromStdString(a.action).mid(1).section(' ', 0, 0).remove(')');
    for (const auto& act : loaded_->domain->actions)
      if (QString::fromStdString(act.name.text).compare(name, Qt::CaseInsensitive) == 0) {
        const QString file = absolute(QString::fromStdString(loaded_->domain->file));
        const int line = static_cast<int>(act.range.begin.line);
        const int col = static_cast<int>(act.range.begin.col);
        html += QString("<br>PDDL: <a href=\"tasp-source:%1#%2:%3\">%4:%2:%3</a>")
                    .arg(file)
                    .arg(line)
                    .arg(col)
                    .arg(QFileInfo(file).fileName());
      }
  }
  attemptDetails_->setHtml(html);
}

// ----------------------------------------------------------------- batch

bool MainWindow::openPlanFile(const QString& projectFile, const QString& planFile,
                              const QString& label) {
  const QString wanted = QFileInfo(projectFile).canonicalFilePath();
  if (wanted.isEmpty()) {
    statusBar()->showMessage(tr("%1: the project %2 does not exist").arg(label, projectFile),
                             10000);
    return false;
  }
  if (wanted != QFileInfo(projectPath_).canonicalFilePath()) {
    if (!maybeSave() || !openProject(wanted)) return false;
  }
  if (!loaded_ || !loaded_->ok()) {
    statusBar()->showMessage(tr("%1: the project %2 does not load").arg(label, wanted), 10000);
    return false;
  }
  QFile f(planFile);
  if (!f.open(QIODevice::ReadOnly)) {
    statusBar()->showMessage(tr("%1: cannot read %2").arg(label, planFile), 10000);
    return false;
  }
  std::string error;
  auto plan = tamp::readRefinedPlan(f.readAll().toStdString(), *loaded_, error);
  if (!plan) {
    statusBar()->showMessage(tr("%1: %2: %3").arg(label, planFile, QString::fromStdString(error)),
                             10000);
    return false;
  }
  // The plan stands alone: no refinement log or verifier result of a run
  // in this window goes with it.
  plan_ = std::make_shared<const tamp::RefinedPlan>(std::move(*plan));
  runLog_.reset();
  verification_.reset();
  refinements_->setLog(nullptr);
  refreshProblems();
  timeline_->setPlan(plan_);
  inspector_->setPlan(plan_);
  trailAction_ = -1;
  onTime(timeline_->time());
  const QString text = tr("%1: %2 actions, %3 s of motion (%4)")
                           .arg(label)
                           .arg(plan_->actions.size())
                           .arg(plan_->duration, 0, 'f', 1)
                           .arg(QDir::toNativeSeparators(planFile));
  statusRun_->setText(text);
  appendLog(text);
  if (auto* d = findChild<QDockWidget*>("dock.timeline")) d->raise();
  return true;
}

// ------------------------------------------------------------- authoring

void MainWindow::resetAuthoring() {
  authorScene_ = loaded_ ? loaded_->scene : nullptr;
  scenePanel_->setScene(authorScene_);
  scenePanel_->select({});
  view_->setManipulated({});
  envelopePanel_->setProject(loaded_, authorScene_);
  envelopePanel_->selectSkill({});
  // Edits of the scene or the project file, typed or made by the panels,
  // reach the panels and the 3D view after a short pause.
  QStringList files{projectPath_};
  if (loaded_ && loaded_->project)
    files << QString::fromStdString(loaded_->project->resolve(loaded_->project->sceneFile));
  for (const QString& f : files)
    if (auto* e = editorFor(f))
      connect(e, &QsciScintilla::textChanged, authorTimer_, qOverload<>(&QTimer::start));
}

void MainWindow::authoringSelect(const QString& part, const QString& skill) {
  if (!skill.isEmpty()) {
    envelopePanel_->selectSkill(skill);
    if (auto* d = findChild<QDockWidget*>("dock.envelope")) d->raise();
    return;
  }
  scenePanel_->select(part);
  const QString base = part.section('/', 0, 0);
  view_->setManipulated(scenePanel_->selected().isEmpty() ? std::string() : base.toStdString());
}

QsciScintilla* MainWindow::undoTarget() const {
  auto* current = qobject_cast<QsciScintilla*>(tabs_->currentWidget());
  if (current && current->hasFocus()) return current;
  // From the Scene or Envelope form: the document its last edit went to,
  // whichever tab is current (the edit is in that document's undo stack).
  QWidget* focus = QApplication::focusWidget();
  if (formEdited_ && focus &&
      (scenePanel_->isAncestorOf(focus) || envelopePanel_->isAncestorOf(focus) ||
       focus == scenePanel_ || focus == envelopePanel_))
    return formEdited_;
  return current;
}

bool MainWindow::applyDocumentEdit(const QString& file, const widgets::DocumentEdit& edit) {
  QsciScintilla* e = editorFor(file);
  if (!e) return false;
  formEdited_ = e;
  const QByteArray before = e->text().toUtf8();
  const auto r = project::replaceYamlValue(
      std::string_view(before.constData(), static_cast<std::size_t>(before.size())), edit.path,
      edit.value, edit.insertMissing);
  if (!r.ok()) {
    const QString msg = tr("%1: cannot edit %2 in %3: %4")
                            .arg(edit.summary, QString::fromStdString(project::toString(edit.path)),
                                 QFileInfo(file).fileName(), QString::fromStdString(r.error));
    statusBar()->showMessage(msg, 8000);
    appendLog(msg);
    return false;
  }
  if (r.text == std::string(before.constData(), static_cast<std::size_t>(before.size())))
    return true;
  // One undo action in the document's own editor: Edit > Undo there takes
  // it back like typing. Scintilla counts UTF-8 bytes, as yaml_edit does.
  e->beginUndoAction();
  if (e->isUtf8()) {
    e->SendScintilla(QsciScintilla::SCI_SETTARGETSTART, static_cast<unsigned long>(r.begin));
    e->SendScintilla(QsciScintilla::SCI_SETTARGETEND, static_cast<unsigned long>(r.end));
    e->SendScintilla(QsciScintilla::SCI_REPLACETARGET,
                     static_cast<unsigned long>(r.replacement.size()), r.replacement.c_str());
  } else {
    e->selectAll();
    e->replaceSelectedText(QString::fromUtf8(r.text.data(), static_cast<qsizetype>(r.text.size())));
  }
  e->endUndoAction();
  statusBar()->showMessage(edit.summary, 3000);
  return true;
}

void MainWindow::reloadEditedDocuments() {
  authorTimer_->stop();
  if (!loaded_ || !loaded_->project) return;
  const QString scenePath =
      QString::fromStdString(loaded_->project->resolve(loaded_->project->sceneFile));
  if (auto* e = editorFor(scenePath)) {
    auto result =
        scene::loadSceneFromString(e->text().toStdString(), scenePath.toStdString(),
                                   QFileInfo(scenePath).absolutePath().toStdString(), meshes_,
                                   project::projectPackages(*loaded_->project, packageResolver()));
    // A scene with errors (half typed) leaves the last good one in place.
    if (result.scene) {
      authorScene_ = result.scene;
      const QString selected = scenePanel_->selected();
      scenePanel_->setScene(authorScene_);
      scenePanel_->select(selected);
      const scene::SceneState state(authorScene_);
      // The same robots, links and objects: move them (the camera stays);
      // otherwise draw the new scene.
      const auto* shown = view_->scene().get();
      bool same = shown && shown->robots.size() == authorScene_->robots.size() &&
                  shown->objects.size() == authorScene_->objects.size();
      for (std::size_t i = 0; same && i < shown->robots.size(); ++i)
        same =
            shown->robots[i].model && authorScene_->robots[i].model &&
            shown->robots[i].model->links().size() == authorScene_->robots[i].model->links().size();
      if (same)
        view_->setState(state);
      else
        view_->setScene(authorScene_);
    }
  }
  if (auto* e = editorFor(projectPath_)) {
    auto fresh = std::make_shared<const project::LoadedProject>(project::loadProjectFromString(
        e->text().toStdString(), projectPath_.toStdString(), meshes_, packageResolver()));
    if (fresh->project) {
      // The Planner form shows what the project file's text says.
      settings_ = fresh->project->planner;
      refreshSettingsForm();
      const QString skill = envelopePanel_->selectedSkill();
      envelopePanel_->setProject(fresh, authorScene_);
      envelopePanel_->selectSkill(skill);
    }
  }
}

}  // namespace tasp::studio
