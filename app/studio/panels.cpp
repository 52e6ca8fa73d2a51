// The panel table (panel_table.hpp) and what MainWindow does with it: each
// panel's widget, the docks, the Panels menu, the default layout and View >
// Reset Layout.
#include <Qsci/qsciscintilla.h>

#include <QDockWidget>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QMenu>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSplitter>
#include <QStatusBar>
#include <QTabWidget>
#include <QTextBrowser>
#include <QTimer>
#include <QTreeWidget>
#include <QUrl>
#include <QVBoxLayout>

#include "main_window.hpp"
#include "panel_table.hpp"
#include "problems_panel.hpp"
#include "tasp/widgets/batch_panel.hpp"
#include "tasp/widgets/envelope_panel.hpp"
#include "tasp/widgets/find_replace_bar.hpp"
#include "tasp/widgets/joint_plot.hpp"
#include "tasp/widgets/plan_panels.hpp"
#include "tasp/widgets/run_history.hpp"
#include "tasp/widgets/scene_panel.hpp"
#include "tasp/widgets/scene_view.hpp"
#include "tasp/widgets/timeline.hpp"
#include "welcome_page.hpp"

namespace tasp::studio {

const std::vector<PanelSpec>& panelTable() {
  using P = PanelSpec::Placement;
  // The default layout: project, planner and the authoring panels tabbed on
  // the left; the 3D view with the editors (and the state) to its right;
  // one bottom row, the timeline beside refinement/problems/log/batch tabs,
  // so the 3D view keeps most of the window.
  // One panel a line: id, title, area, placement, beside, raised, size, make.
  // clang-format off
  static const std::vector<PanelSpec> table{
      {"view", QT_TR_NOOP("3D View"), Qt::RightDockWidgetArea, P::Alone, nullptr, false, {600, 600}, &MainWindow::makeSceneView},
      {"welcome", QT_TR_NOOP("Welcome"), Qt::RightDockWidgetArea, P::TabbedWith, "view", false, {}, &MainWindow::makeWelcomePage},
      {"project", QT_TR_NOOP("Project"), Qt::LeftDockWidgetArea, P::Alone, nullptr, true, {240, 600}, &MainWindow::makeProjectTree},
      {"planner", QT_TR_NOOP("Planner"), Qt::LeftDockWidgetArea, P::TabbedWith, "project", false, {}, &MainWindow::makePlannerPanel},
      {"editors", QT_TR_NOOP("Editors"), Qt::RightDockWidgetArea, P::RightOf, "view", true, {440, 600}, &MainWindow::makeEditorTabs},
      {"state", QT_TR_NOOP("State"), Qt::RightDockWidgetArea, P::TabbedWith, "editors", false, {}, &MainWindow::makeStateInspector},
      {"timeline", QT_TR_NOOP("Timeline"), Qt::BottomDockWidgetArea, P::Alone, nullptr, false, {720, 200}, &MainWindow::makeTimeline},
      {"refinement", QT_TR_NOOP("Refinement"), Qt::BottomDockWidgetArea, P::RightOf, "timeline", true, {560, 200}, &MainWindow::makeRefinementPanel},
      {"problems", QT_TR_NOOP("Problems"), Qt::BottomDockWidgetArea, P::TabbedWith, "refinement", false, {}, &MainWindow::makeProblemsPanel},
      {"log", QT_TR_NOOP("Log"), Qt::BottomDockWidgetArea, P::TabbedWith, "refinement", false, {}, &MainWindow::makeLogPanel},
      {"scene", QT_TR_NOOP("Scene"), Qt::LeftDockWidgetArea, P::TabbedWith, "project", false, {}, &MainWindow::makeScenePanel},
      {"envelope", QT_TR_NOOP("Envelope"), Qt::LeftDockWidgetArea, P::TabbedWith, "project", false, {}, &MainWindow::makeEnvelopePanel},
      {"batch", QT_TR_NOOP("Batch"), Qt::BottomDockWidgetArea, P::TabbedWith, "refinement", false, {}, &MainWindow::makeBatchPanel},
      {"runs", QT_TR_NOOP("Runs"), Qt::BottomDockWidgetArea, P::TabbedWith, "refinement", false, {}, &MainWindow::makeRunHistory},
  };
  // clang-format on
  return table;
}

QDockWidget* MainWindow::panelDock(const char* id) const {
  return findChild<QDockWidget*>(dockName(id), Qt::FindDirectChildrenOnly);
}

void MainWindow::buildPanels() {
  // The 3D view is a panel like the others (it can be moved, floated onto a
  // second screen or closed), so the window has no central widget and the
  // dock areas share all of it.
  setDockNestingEnabled(true);
  panelsMenu_ = new QMenu(tr("&Panels"), this);
  for (const PanelSpec& p : panelTable()) {
    auto* d = new QDockWidget(tr(p.title), this);
    d->setObjectName(dockName(p.id));  // saveState() keys on it
    d->setWidget((this->*p.make)());
    panelsMenu_->addAction(d->toggleViewAction());
  }
  connectPanels();
  applyDefaultLayout();
  statusRun_ = new QLabel(tr("Ready"), this);
  // Not stretched: the left of the bar stays free for status messages.
  statusRun_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  statusBar()->addPermanentWidget(statusRun_);
}

void MainWindow::applyDefaultLayout() {
  QList<QDockWidget*> sized;
  QList<int> widths, heights;
  // Splits first, tabs after: a dock split beside one that is already in a
  // tab group would be tabbed into that group instead (QMainWindow).
  for (const PanelSpec& p : panelTable()) {
    QDockWidget* d = panelDock(p.id);
    addDockWidget(p.area, d);
    if (p.beside && p.placement == PanelSpec::Placement::RightOf)
      splitDockWidget(panelDock(p.beside), d, Qt::Horizontal);
    if (!p.size.isEmpty()) {
      sized << d;
      widths << p.size.width();
      heights << p.size.height();
    }
  }
  for (const PanelSpec& p : panelTable())
    if (p.beside && p.placement == PanelSpec::Placement::TabbedWith)
      tabifyDockWidget(panelDock(p.beside), panelDock(p.id));
  for (const PanelSpec& p : panelTable())
    if (p.raised) panelDock(p.id)->raise();
  resizeDocks(sized, widths, Qt::Horizontal);
  resizeDocks(sized, heights, Qt::Vertical);
}

void MainWindow::resetLayout() {
  // Every panel back where the table puts it, shown and docked.
  for (const PanelSpec& p : panelTable()) {
    QDockWidget* d = panelDock(p.id);
    d->setFloating(false);
    removeDockWidget(d);
  }
  applyDefaultLayout();
  for (const PanelSpec& p : panelTable()) panelDock(p.id)->show();
  for (const PanelSpec& p : panelTable())
    if (p.raised) panelDock(p.id)->raise();
  raiseStartPanel();
}

// ------------------------------------------------------------ the panels

QWidget* MainWindow::makeSceneView() {
  view_ = new widgets::SceneView(this);
  view_->setMinimumSize(320, 240);
  connect(view_, &widgets::SceneView::picked, this, [this](const QString& name) {
    view_->setHighlighted(name.isEmpty() ? std::vector<std::string>{}
                                         : std::vector<std::string>{name.toStdString()});
    statusBar()->showMessage(name.isEmpty() ? tr("Nothing there") : tr("Picked %1").arg(name),
                             4000);
  });
  return view_;
}

QWidget* MainWindow::makeProjectTree() {
  projectTree_ = new QTreeWidget(this);
  projectTree_->setHeaderLabels({tr("Project")});
  return projectTree_;
}

QWidget* MainWindow::makePlannerPanel() {
  settingsPanel_ = new QWidget(this);
  auto* sv = new QVBoxLayout(settingsPanel_);
  settingsForm_ = new QFormLayout;
  sv->addLayout(settingsForm_);
  auto* runRow = new QHBoxLayout;
  auto* runButton = new QPushButton(tr("Run (F5)"), settingsPanel_);
  auto* cancelButton = new QPushButton(tr("Cancel (Shift+F5)"), settingsPanel_);
  runButton->setObjectName("runButton");
  cancelButton->setObjectName("cancelButton");
  connect(runButton, &QPushButton::clicked, this, [this] { run(); });
  connect(cancelButton, &QPushButton::clicked, this, &MainWindow::cancelRun);
  runRow->addWidget(runButton);
  runRow->addWidget(cancelButton);
  sv->addLayout(runRow);
  sv->addStretch(1);
  buildSettingsForm();
  return settingsPanel_;
}

QWidget* MainWindow::makeEditorTabs() {
  // The editor tabs with the Find/Replace bar under them, searching the
  // current tab.
  auto* panel = new QWidget(this);
  auto* layout = new QVBoxLayout(panel);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(0);
  tabs_ = new QTabWidget(panel);
  tabs_->setDocumentMode(true);
  tabs_->setMovable(true);
  findBar_ = new widgets::FindReplaceBar(panel);
  layout->addWidget(tabs_, 1);
  layout->addWidget(findBar_);
  connect(tabs_, &QTabWidget::currentChanged, this,
          [this] { findBar_->setEditor(qobject_cast<QsciScintilla*>(tabs_->currentWidget())); });
  return panel;
}

QWidget* MainWindow::makeStateInspector() {
  inspector_ = new widgets::StateInspector(this);
  return inspector_;
}

QWidget* MainWindow::makeTimeline() {
  // The timeline with the selected lane's values plotted under it.
  auto* panel = new QSplitter(Qt::Vertical, this);
  timeline_ = new widgets::Timeline(panel);
  connect(timeline_, &widgets::Timeline::timeChanged, this, &MainWindow::onTime);
  jointPlot_ = new widgets::JointPlot(panel);
  connect(timeline_, &widgets::Timeline::planChanged, jointPlot_, &widgets::JointPlot::setPlan);
  connect(timeline_, &widgets::Timeline::timeChanged, jointPlot_, &widgets::JointPlot::setTime);
  connect(timeline_, &widgets::Timeline::laneSelected, jointPlot_, &widgets::JointPlot::setLane);
  connect(jointPlot_, &widgets::JointPlot::laneChanged, timeline_, &widgets::Timeline::selectLane);
  panel->addWidget(timeline_);
  panel->addWidget(jointPlot_);
  return panel;
}

QWidget* MainWindow::makeRunHistory() {
  runHistory_ = new widgets::RunHistory(this);
  connect(runHistory_, &widgets::RunHistory::openRequested, this, &MainWindow::openRun);
  return runHistory_;
}

QWidget* MainWindow::makeRefinementPanel() {
  auto* panel = new QSplitter(Qt::Vertical, this);
  refinements_ = new widgets::RefinementTree(panel);
  attemptDetails_ = new QTextBrowser(panel);
  attemptDetails_->setOpenLinks(false);
  connect(attemptDetails_, &QTextBrowser::anchorClicked, this, [this](const QUrl& url) {
    // tasp-source:FILE#LINE:COL
    const QString frag = url.fragment();
    jumpTo(url.path(), frag.section(':', 0, 0).toInt(), frag.section(':', 1, 1).toInt());
  });
  connect(refinements_, &widgets::RefinementTree::attemptSelected, this, &MainWindow::showAttempt);
  return panel;
}

QWidget* MainWindow::makeProblemsPanel() {
  problems_ = new ProblemsPanel(this);
  connect(problems_, &ProblemsPanel::jumpRequested, this, &MainWindow::jumpTo);
  return problems_;
}

QWidget* MainWindow::makeLogPanel() {
  log_ = new QPlainTextEdit(this);
  log_->setReadOnly(true);
  log_->setMaximumBlockCount(20000);
  return log_;
}

QWidget* MainWindow::makeScenePanel() {
  scenePanel_ = new widgets::ScenePanel(this);
  connect(scenePanel_, &widgets::ScenePanel::editRequested, this,
          [this](const widgets::DocumentEdit& e) {
            if (loaded_ && loaded_->project)
              applyDocumentEdit(
                  QString::fromStdString(loaded_->project->resolve(loaded_->project->sceneFile)),
                  e);
          });
  return scenePanel_;
}

QWidget* MainWindow::makeEnvelopePanel() {
  envelopePanel_ = new widgets::EnvelopePanel(this);
  connect(envelopePanel_, &widgets::EnvelopePanel::editRequested, this,
          [this](const widgets::DocumentEdit& e) { applyDocumentEdit(projectPath_, e); });
  return envelopePanel_;
}

QWidget* MainWindow::makeBatchPanel() {
  batchPanel_ = new widgets::BatchPanel(this);
  connect(batchPanel_, &widgets::BatchPanel::statusMessage, this,
          [this](const QString& text) { statusBar()->showMessage(text, 10000); });
  connect(batchPanel_, &widgets::BatchPanel::planRequested, this,
          [this](const QString& project, const QString& plan, const QString& id) {
            openPlanFile(project, plan, tr("batch run %1").arg(id));
          });
  return batchPanel_;
}

QWidget* MainWindow::makeWelcomePage() {
  welcome_ = new WelcomePage(this);
  welcome_->setExamplesFolder(examplesFolder());
  connect(welcome_, &WelcomePage::openRequested, this, [this](const QString& project) {
    if (maybeSave()) openProject(project);
  });
  connect(welcome_, &WelcomePage::newProjectRequested, this, &MainWindow::newProject);
  connect(welcome_, &WelcomePage::openDialogRequested, this, &MainWindow::openDialog);
  return welcome_;
}

QString MainWindow::examplesFolder() const {
  // The shipped models are the package tasp_models in projects/models; the
  // examples are the folders beside it.
  const auto models = packageResolver().findPackage("tasp_models");
  if (!models.ok()) return {};
  return QFileInfo(QString::fromStdString(models.path)).absolutePath();
}

// Connections between panels, made once all of them exist.
void MainWindow::connectPanels() {
  connect(timeline_, &widgets::Timeline::actionChanged, inspector_,
          &widgets::StateInspector::setAction);
  connect(projectTree_, &QTreeWidget::itemActivated, this, [this](QTreeWidgetItem* item) {
    const QString file = item->data(0, Qt::UserRole).toString();
    if (!file.isEmpty()) {
      if (auto* e = openEditor(file)) tabs_->setCurrentWidget(e);
      return;
    }
    const QString part = item->data(0, Qt::UserRole + 1).toString();
    if (!part.isEmpty()) view_->setHighlighted({part.toStdString()});
  });
  connect(projectTree_, &QTreeWidget::currentItemChanged, this, [this](QTreeWidgetItem* item) {
    if (!item) return;
    const QString part = item->data(0, Qt::UserRole + 1).toString();
    if (!part.isEmpty()) view_->setHighlighted({part.toStdString()});
  });

  // Authoring. Selection: a click in 3D or a row of the project tree.
  authorTimer_ = new QTimer(this);
  authorTimer_->setSingleShot(true);
  authorTimer_->setInterval(300);
  connect(authorTimer_, &QTimer::timeout, this, &MainWindow::reloadEditedDocuments);
  connect(view_, &widgets::SceneView::picked, this, [this](const QString& name) {
    authoringSelect(name, {});
    // A click moves only what can move: a wall or a table is selected (the
    // Scene panel edits it) but gets no handle to be dragged off by mistake.
    if (!view_->isMovable(name.toStdString())) view_->setManipulated({});
  });
  connect(view_, &widgets::SceneView::bannerCleared, this, [this] {
    clearAttempt();
    onTime(timeline_->time());
  });
  connect(projectTree_, &QTreeWidget::currentItemChanged, this, [this](QTreeWidgetItem* item) {
    if (!item) return;
    const QString part = item->data(0, Qt::UserRole + 1).toString();
    // Skill rows read "Name  (kind, action)" under "Skills".
    const bool skill = item->parent() && item->parent()->text(0) == tr("Skills");
    authoringSelect(part, skill ? item->text(0).section("  (", 0, 0) : QString());
  });
  // Live: the panel's state in 3D; committed: a text edit of the scene.
  connect(scenePanel_, &widgets::ScenePanel::stateChanged, this, [this] {
    if (scenePanel_->state()) view_->setState(*scenePanel_->state());
  });
  connect(view_, &widgets::SceneView::poseDragged, this,
          [this](const QString& name, double x, double y, double z, double roll, double pitch,
                 double yaw, bool finished) {
            scenePanel_->setPose(name, {scene::fromRpy(roll, pitch, yaw), {x, y, z}}, finished);
          });
  connect(envelopePanel_, &widgets::EnvelopePanel::overlaysChanged, this,
          [this] { view_->setOverlays(envelopePanel_->overlays()); });
}

}  // namespace tasp::studio
