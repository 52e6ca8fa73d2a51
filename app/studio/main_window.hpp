#pragma once
// The studio's window: documents (the project file, its domain, problem and
// scene as editor tabs), the 3D view in the middle, and dockable panels
// around it: project tree, planner settings, timeline, state inspector,
// refinement tree, problems and log. It assembles widgets/ and owns the
// documents; planning and playback are the core's (through PlanRunner and
// tamp::worldAt), exactly as `tasp` uses them.
#include <QMainWindow>
#include <QPointer>
#include <QStringList>
#include <array>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "problems_panel.hpp"
#include "tasp/project/project.hpp"
#include "tasp/scene/mesh.hpp"
#include "tasp/scene/package_resolver.hpp"
#include "tasp/widgets/plan_runner.hpp"
#include "tasp/widgets/robot_source_form.hpp"

class QAction;
class QMessageBox;
class QDockWidget;
class QFormLayout;
class QLabel;
class QMenu;
class QPlainTextEdit;
class QTabWidget;
class QTextBrowser;
class QTimer;
class QTreeWidget;
class QTreeWidgetItem;
class QUndoStack;
class QsciScintilla;

namespace tasp::widgets {
class BatchPanel;
class PddlEditor;
class RefinementTree;
class SceneView;
class StateInspector;
class Timeline;
class ScenePanel;
class EnvelopePanel;
class FindReplaceBar;
class JointPlot;
class RunHistory;
struct DocumentEdit;
}  // namespace tasp::widgets

namespace tasp::studio {

class DiskChangeWatch;
class WelcomePage;
class FrameExporter;
struct PanelSpec;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  // Interactive: the user's window (saved layout and theme restored and
  // saved, recent files, autosave and its recovery, dialogs). Scripted
  // (tasp-studio --screenshot/--frames): none of these; errors go to stderr,
  // so the output depends only on the arguments and nothing waits on a user.
  enum class Mode { Interactive, Scripted };
  explicit MainWindow(Mode mode = Mode::Interactive, QWidget* parent = nullptr);
  ~MainWindow() override;

  // Opens a project (its file, or a folder holding project.yaml) and the
  // files it names. A project with errors opens anyway: its files are in the
  // editors and the errors in Problems.
  bool openProject(const QString& path);
  // Shows a robot alone in the 3D view (File > Open of a URDF); its
  // diagnostics go to Problems. No project is open afterwards.
  bool openRobot(const widgets::RobotSource& source);
  // File > New Project from Robot: the dialog, then the project it wrote.
  void newProjectFromRobot();
  // File > New Project: the same dialog on the Panda shipped in
  // projects/models (shippedRobot), then the project it wrote.
  void newProject();
  [[nodiscard]] std::optional<widgets::RobotSource> shippedRobot() const;
  // Folders searched first for ROS packages (`tasp-studio --package-path`),
  // before the project's `packages:` and the environment's.
  void setPackagePaths(const QStringList& folders) { packagePaths_ = folders; }
  [[nodiscard]] scene::PackageResolver packageResolver() const;
  [[nodiscard]] QString projectPath() const { return projectPath_; }
  // The loaded project (null before one is opened); reloaded from disk on
  // every run.
  [[nodiscard]] const std::shared_ptr<const project::LoadedProject>& loaded() const {
    return loaded_;
  }

  // Runs the planner on the saved project with the settings in the Planner
  // panel (unsaved editors are saved first, like an IDE before a build).
  bool run();
  void cancelRun();
  // Saves every modified document; false when one cannot be written.
  bool saveAll();
  // File > Save As without the dialog: writes the document open at
  // `documentPath` (absolute) to `newPath`, which it is from then on.
  bool saveAs(const QString& documentPath, const QString& newPath);
  // Writes every modified document's text beside it (".NAME.tasp-autosave");
  // a timer calls it every 30 s, and openProject offers such copies back.
  void autosave();

  void setDarkTheme(bool dark);
  [[nodiscard]] bool darkTheme() const { return dark_; }

  // Panels, for scripting and the GUI tests.
  [[nodiscard]] widgets::SceneView* sceneView() const { return view_; }
  [[nodiscard]] widgets::Timeline* timeline() const { return timeline_; }
  [[nodiscard]] widgets::PlanRunner* runner() const { return runner_; }
  [[nodiscard]] widgets::StateInspector* stateInspector() const { return inspector_; }
  [[nodiscard]] widgets::RefinementTree* refinementTree() const { return refinements_; }
  [[nodiscard]] QTreeWidget* problemsPanel() const { return problems_; }
  [[nodiscard]] QPlainTextEdit* logPanel() const { return log_; }
  [[nodiscard]] QTabWidget* editorTabs() const { return tabs_; }
  [[nodiscard]] QMenu* panelsMenu() const { return panelsMenu_; }
  // Find/Replace (Ctrl+F, Ctrl+H) under the editor tabs.
  [[nodiscard]] widgets::FindReplaceBar* findBar() const { return findBar_; }
  // The selected timeline lane's values over the plan, under the timeline.
  [[nodiscard]] widgets::JointPlot* jointPlot() const { return jointPlot_; }
  // The Runs panel: every run of this session.
  [[nodiscard]] widgets::RunHistory* runHistory() const { return runHistory_; }
  // Shows run `index` of the Runs panel again (its plan, log and verdict),
  // opening its project first when another is open; false when it cannot.
  bool openRun(int index);
  // The dock of a panel of the table (panel_table.hpp) by its id, or null.
  [[nodiscard]] QDockWidget* panelDock(const char* id) const;
  // The welcome page (shown while no project is open) and the folder of
  // the shipped examples it lists ("" when not found).
  [[nodiscard]] WelcomePage* welcomePage() const { return welcome_; }
  [[nodiscard]] QString examplesFolder() const;
  // View > Reset Layout: every panel shown, docked where the table puts it.
  void resetLayout();
  [[nodiscard]] QUndoStack* settingsUndo() const { return settingsUndo_; }
  // The editor of a file of the project (absolute path), or null.
  [[nodiscard]] QsciScintilla* editorFor(const QString& path) const;
  [[nodiscard]] widgets::PddlEditor* domainEditor() const;
  [[nodiscard]] widgets::PddlEditor* problemEditor() const;
  // The planner settings the next run uses.
  [[nodiscard]] const project::PlannerSettings& settings() const { return settings_; }
  // Changes one setting as the form does (undoable); the error when refused.
  std::optional<std::string> setSetting(const std::string& key, const std::string& value);
  // Shows a failed attempt of the last run's log in 3D: the world at that
  // step, the base where the sample put it, the colliding parts red.
  void showAttempt(int attempt);
  // Problems panel entries as text ("file:line:col: severity: message").
  [[nodiscard]] QStringList problemLines() const;

  // Authoring (scene and envelope editing): the panels, and the path every
  // form edit takes: one undoable text edit of the document's editor.
  [[nodiscard]] widgets::ScenePanel* scenePanel() const { return scenePanel_; }
  [[nodiscard]] widgets::EnvelopePanel* envelopePanel() const { return envelopePanel_; }
  // The Batch panel (a batch's results, a small batch run on this machine).
  [[nodiscard]] widgets::BatchPanel* batchPanel() const { return batchPanel_; }
  // Shows a plan file written by `tasp plan --out` (a batch run's kept
  // plan) in the timeline and 3D view, opening `projectFile` first when it
  // is not the open project; false, and a status message, when the plan
  // does not fit the project.
  bool openPlanFile(const QString& projectFile, const QString& planFile, const QString& label);
  // Edits one value of a document open in an editor (absolute path) in
  // place (yaml_edit); false, and a status message, when it cannot.
  bool applyDocumentEdit(const QString& file, const widgets::DocumentEdit& edit);
  // Re-reads the scene and project editors' texts into the authoring panels
  // and the 3D view now, instead of after the edit debounce.
  void reloadEditedDocuments();

  // The end-effector trail of the current action (the skill's end effector,
  // else the one of the group that moves), drawn in the 3D view when on.
  void setTrailShown(bool on);
  [[nodiscard]] bool trailShown() const { return trail_; }
  // The trail's points for an action (world positions of the tool frame,
  // sampled along its segments); empty when it has no end effector.
  [[nodiscard]] std::vector<std::array<double, 3>> trailOf(int action) const;
  // Writes PNG frames of [t0, t1] at `fps` into `dir` (frame_00000.png ...)
  // and, when ffmpeg is installed and `video` is not empty, a video made of
  // them. Returns the number of frames written, -1 on an error (`error`).
  // Waits for the export (FrameExporter), the event loop running meanwhile.
  int exportFrames(const QString& dir, double t0, double t1, double fps, bool viewOnly,
                   const QString& video, QString* error);
  // The same export without waiting (File > Export Frames, with a progress
  // dialog): the exporter, which deletes itself after `finished`, or null
  // and `error`.
  FrameExporter* startFrameExport(const QString& dir, double t0, double t1, double fps,
                                  bool viewOnly, const QString& video, QString* error);

  // "Trust this project's programs?": a project whose skills name programs
  // not in the per-user trust file (tasp/project/trust.hpp) gets a dialog
  // listing the exact command lines; "Trust" adds them to the file, which
  // `tasp execute` reads. Shown (non-modal) after openProject, and from the
  // Run menu. Returns the dialog (null when every program is trusted).
  QMessageBox* offerTrust();
  // Scripted runs (screenshots) show no dialog.
  void setTrustPrompt(bool on) { trustPrompt_ = on; }
  [[nodiscard]] Mode mode() const { return mode_; }
  // The status bar's account of the last run ("Solved: 4 actions (run 1,
  // seed 1, 0.52 s)", or why there is no plan); scripted mode prints it.
  [[nodiscard]] QString runStatus() const;

 Q_SIGNALS:
  void runFinished(bool solved);

 protected:
  void closeEvent(QCloseEvent* event) override;

 private:
  void buildActions();
  // The docks and the Panels menu from the panel table (panels.cpp).
  friend const std::vector<PanelSpec>& panelTable();
  void buildPanels();
  void connectPanels();
  void applyDefaultLayout();
  QWidget* makeSceneView();
  QWidget* makeProjectTree();
  QWidget* makePlannerPanel();
  QWidget* makeEditorTabs();
  QWidget* makeStateInspector();
  QWidget* makeTimeline();
  QWidget* makeRefinementPanel();
  QWidget* makeProblemsPanel();
  QWidget* makeLogPanel();
  QWidget* makeScenePanel();
  QWidget* makeEnvelopePanel();
  QWidget* makeBatchPanel();
  QWidget* makeWelcomePage();
  void raiseStartPanel();
  QWidget* makeRunHistory();
  // The editor Edit > Undo/Redo act on: the focused editor; from the Scene
  // or Envelope form, the document the form last edited; else the current tab.
  [[nodiscard]] QsciScintilla* undoTarget() const;
  void rebuildRecentMenu();
  void addRecent(const QString& path);
  void openDialog();
  bool saveCurrent();
  bool saveCurrentAs();
  // After Save As of `from` as `to`: the project file is `to` from now on,
  // or the project file names `to` where it named `from`.
  void repointProject(const QString& from, const QString& to);
  // Before a save writes `path`: true unless another program changed it
  // since the studio read or wrote it and the user does not overwrite it
  // (scripted mode never overwrites such a file).
  bool mayOverwrite(const QString& path);
  bool maybeSave();  // asks about unsaved documents; false: the user cancelled
  QsciScintilla* openEditor(const QString& path);
  void closeEditors();
  void fillProjectTree();
  void buildSettingsForm();
  void refreshSettingsForm();
  void refreshProblems();
  void jumpTo(const QString& file, int line, int col);
  void onTime(double t);
  // Leaves a failure's attempt shown by showAttempt: banner and highlight go.
  void clearAttempt();
  void onRunFinished(const widgets::RunOutcome& outcome);
  // Puts a run's results on screen: plan, log, verdict, status.
  void showRun(const widgets::RunOutcome& outcome);
  void onProgress(const widgets::RunProgress& p);
  void updateTitle();
  void offerRecovery();
  void appendLog(const QString& line);
  // A warning: a message box, or in scripted mode a line on stderr.
  void warn(const QString& title, const QString& text);
  void resetAuthoring();  // after a project is opened
  void authoringSelect(const QString& part, const QString& skill);

  Mode mode_ = Mode::Interactive;
  // Runs' results belong to the project they ran on: every open bumps the
  // generation, a run remembers the one it started in, and a result from an
  // older one is dropped (PlanRunner::started/finished).
  DiskChangeWatch* diskWatch_ = nullptr;
  int projectGeneration_ = 0;
  int runGeneration_ = -1;
  QString projectPath_;
  QStringList packagePaths_;
  std::shared_ptr<const project::LoadedProject> loaded_;
  scene::MeshCache meshes_;
  project::PlannerSettings settings_;
  std::shared_ptr<const tamp::RefinedPlan> plan_;
  std::shared_ptr<const tamp::RefinementLog> runLog_;
  // The verifier's result on the last plan, shown in Problems.
  std::shared_ptr<const verify::VerifyResult> verification_;
  bool dark_ = false;
  bool trustPrompt_ = true;
  bool trail_ = false;
  bool attemptShown_ = false;     // the 3D view shows an attempt, not the plan
  bool movingToAttempt_ = false;  // showAttempt is moving the timeline
  int trailAction_ = -1;

  widgets::SceneView* view_ = nullptr;
  widgets::Timeline* timeline_ = nullptr;
  widgets::ScenePanel* scenePanel_ = nullptr;
  widgets::EnvelopePanel* envelopePanel_ = nullptr;
  widgets::BatchPanel* batchPanel_ = nullptr;
  WelcomePage* welcome_ = nullptr;
  QTimer* authorTimer_ = nullptr;                    // debounces reloads after document edits
  std::shared_ptr<const scene::Scene> authorScene_;  // the scene editor's text, loaded
  widgets::PlanRunner* runner_ = nullptr;
  widgets::StateInspector* inspector_ = nullptr;
  widgets::RefinementTree* refinements_ = nullptr;
  QTextBrowser* attemptDetails_ = nullptr;
  QTreeWidget* projectTree_ = nullptr;
  ProblemsPanel* problems_ = nullptr;
  QPlainTextEdit* log_ = nullptr;
  QTabWidget* tabs_ = nullptr;
  widgets::FindReplaceBar* findBar_ = nullptr;
  widgets::JointPlot* jointPlot_ = nullptr;
  widgets::RunHistory* runHistory_ = nullptr;
  QPointer<QsciScintilla> formEdited_;  // the document the last form edit went to
  QWidget* settingsPanel_ = nullptr;
  QFormLayout* settingsForm_ = nullptr;
  QUndoStack* settingsUndo_ = nullptr;
  QLabel* statusRun_ = nullptr;
  QMenu* panelsMenu_ = nullptr;
  QMenu* recentMenu_ = nullptr;
  QAction* runAction_ = nullptr;
  QAction* cancelAction_ = nullptr;
  QAction* darkAction_ = nullptr;
  std::map<QString, QPointer<QsciScintilla>> editors_;  // absolute path -> editor
};

}  // namespace tasp::studio
