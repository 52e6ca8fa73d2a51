#pragma once
// widgets/BatchPanel: a batch's results in the studio (issue 19). It opens
// an output folder of `tasp batch run` (OUT/results.jsonl, read by
// core/batch as `tasp batch report` and `collect` read it) and shows the
// report's table (per task x setting combination) and one row per run; it
// runs a small batch on this machine as a child process of the `tasp`
// binary (`tasp batch run FILE -j N --keep-plans`), so a run's crash stays
// out of the studio and the GUI thread never waits: progress comes from the
// process's plain progress lines, the tables from re-reading the results
// file as runs finish, and Cancel sends SIGINT, after which `tasp` records
// no unfinished run and Resume picks up the rest. A double-click on a run
// asks the window to show that run's kept plan (planRequested).
#include <QString>
#include <QWidget>
#include <vector>

class QCheckBox;
class QLabel;
class QProcess;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QStandardItemModel;
class QTableView;
class QTabWidget;
class QModelIndex;
class QChartView;

namespace tasp::widgets {

class BatchPanel : public QWidget {
  Q_OBJECT
 public:
  explicit BatchPanel(QWidget* parent = nullptr);
  ~BatchPanel() override;

  // Shows the results of an output folder (a folder holding results.jsonl,
  // or that file); false, and a status message, when there is none.
  bool openResults(const QString& folder);
  // Re-reads the open folder's results file (the tables keep their sorting).
  void refresh();
  // Starts `tasp batch run FILE -j jobs --keep-plans [--resume]`; false, and
  // a status message, when the batch file has errors (located, as tasp
  // prints them) or a batch is already running.
  bool runBatch(const QString& batchFile);
  // SIGINT to the running batch: it stops its runs and records none of the
  // unfinished ones (finished() follows).
  void cancel();
  [[nodiscard]] bool running() const;

  // The `tasp` binary the panel starts: by default tasp beside this
  // program (installed: bin/), else the build tree's app/cli/tasp, else
  // the one on PATH.
  void setTaspExecutable(const QString& path) { tasp_ = path; }
  [[nodiscard]] QString taspExecutable() const { return tasp_; }
  void setJobs(int jobs);
  void setResume(bool on);

  [[nodiscard]] QString folder() const { return folder_; }
  // The tables, for the window and the GUI tests: the summary (one row per
  // report row) and the runs (one row per recorded run), both sortable.
  [[nodiscard]] QTableView* summaryTable() const { return summary_; }
  [[nodiscard]] QTableView* runsTable() const { return runs_; }
  [[nodiscard]] QStandardItemModel* summaryModel() const { return summaryModel_; }
  [[nodiscard]] QStandardItemModel* runsModel() const { return runsModel_; }
  [[nodiscard]] QTabWidget* tabs() const { return tabs_; }
  [[nodiscard]] QProcess* process() const { return process_; }
  // "done/total" of the running (or last) batch, from its progress lines.
  [[nodiscard]] int done() const { return done_; }
  [[nodiscard]] int total() const { return total_; }
  // Column of the runs table holding the run's id.
  static constexpr int kRunIdColumn = 0;

  // Double-click of a runs-table row (a source row of runsModel()).
  void activateRun(int modelRow);

 Q_SIGNALS:
  // A run's kept plan (OUT/runs/<id>/plan.json) for the project it ran on.
  void planRequested(const QString& projectFile, const QString& planFile, const QString& runId);
  void statusMessage(const QString& text);
  // The batch process ended: its exit code (0: all recorded; tasp's
  // cancelled code after Cancel), or -1 when it crashed.
  void batchFinished(int exitCode);

 private:
  void chooseResults();
  void chooseBatch();
  void onOutput();
  void onFinished(int exitCode, bool crashed);
  void setRunning(bool on);
  void say(const QString& text);

  QString tasp_, folder_, batchFile_;
  QString pending_;   // a partial line of the process's output
  QString lastLine_;  // its last line other than a progress line (an error's)
  bool cancelled_ = false;
  int done_ = 0, total_ = 0;
  QProcess* process_ = nullptr;
  QLabel* folderLabel_ = nullptr;
  QLabel* progressLabel_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QPushButton* openButton_ = nullptr;
  QPushButton* runButton_ = nullptr;
  QPushButton* cancelButton_ = nullptr;
  QSpinBox* jobs_ = nullptr;
  QCheckBox* resume_ = nullptr;
  QTabWidget* tabs_ = nullptr;
  QTableView* summary_ = nullptr;
  QTableView* runs_ = nullptr;
  QStandardItemModel* summaryModel_ = nullptr;
  QStandardItemModel* runsModel_ = nullptr;
  // The report's three plots (widgets/report_plots), redrawn with the tables.
  std::vector<QChartView*> plots_;
};

}  // namespace tasp::widgets
