#include "tasp/widgets/batch_panel.hpp"

#include <signal.h>

#include <QApplication>
#include <QChart>
#include <QChartView>
#include <QCheckBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QProcess>
#include <QProgressBar>
#include <QPushButton>
#include <QRegularExpression>
#include <QSpinBox>
#include <QStandardItemModel>
#include <QStandardPaths>
#include <QTabWidget>
#include <QTableView>
#include <QThread>
#include <QVBoxLayout>
#include <memory>
#include <set>
#include <utility>

#include "tasp/batch/batch_file.hpp"
#include "tasp/batch/report.hpp"
#include "tasp/batch/run_record.hpp"
#include "tasp/motion/motion.hpp"
#include "tasp/report_plots/report_charts.hpp"
#include "tasp/symbolic/planners.hpp"

namespace tasp::widgets {
namespace {

// Sorting uses this role: numbers sort as numbers, "-" (no value) first.
constexpr int kSortRole = Qt::UserRole;

QString fromStd(const std::string& s) { return QString::fromStdString(s); }

QStandardItem* textItem(const QString& text) {
  auto* item = new QStandardItem(text);
  item->setData(text, kSortRole);
  item->setEditable(false);
  return item;
}

QStandardItem* numberItem(double value, int digits, bool present = true) {
  auto* item = new QStandardItem(present ? QString::number(value, 'f', digits) : QString("-"));
  item->setData(present ? value : -1.0, kSortRole);
  item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
  item->setEditable(false);
  return item;
}

QString settingsText(const std::vector<batch::Setting>& settings) {
  QStringList parts;
  for (const auto& [k, v] : settings) parts << fromStd(k + "=" + v);
  return parts.isEmpty() ? QStringLiteral("(project's)") : parts.join(' ');
}

// Failures are coloured the same in both tables, readable in either theme.
void colourRow(const QList<QStandardItem*>& row, const QColor& background) {
  for (QStandardItem* item : row) {
    item->setBackground(background);
    item->setForeground(QColor(Qt::black));
  }
}
const QColor kFailed(255, 196, 196), kPartly(255, 230, 170);

// The planner names the batch file's Choice settings accept, as tasp's.
std::vector<std::string> choiceNames(const std::string& choicesOf) {
  if (choicesOf == "task_planners") return symbolic::plannerNames();
  if (choicesOf == "motion_planners") return motion::plannerNames();
  return {};
}

QString findTasp() {
  const QString here = QApplication::applicationDirPath();
  for (const QString& candidate : {here + "/tasp", here + "/../cli/tasp"})
    if (QFileInfo(candidate).isExecutable()) return QFileInfo(candidate).canonicalFilePath();
  return QStandardPaths::findExecutable("tasp");
}

}  // namespace

BatchPanel::BatchPanel(QWidget* parent) : QWidget(parent), tasp_(findTasp()) {
  setObjectName("batchPanel");
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);

  auto* bar = new QHBoxLayout;
  openButton_ = new QPushButton(tr("Open Results..."), this);
  openButton_->setObjectName("batch.open");
  runButton_ = new QPushButton(tr("Run Batch..."), this);
  runButton_->setObjectName("batch.run");
  cancelButton_ = new QPushButton(tr("Cancel"), this);
  cancelButton_->setObjectName("batch.cancel");
  cancelButton_->setEnabled(false);
  jobs_ = new QSpinBox(this);
  jobs_->setObjectName("batch.jobs");
  jobs_->setRange(1, 256);
  jobs_->setValue(std::max(1, QThread::idealThreadCount()));
  jobs_->setPrefix(tr("-j "));
  jobs_->setToolTip(tr("Runs at a time (tasp batch run -j)"));
  resume_ = new QCheckBox(tr("Resume"), this);
  resume_->setObjectName("batch.resume");
  resume_->setToolTip(tr("Skip the runs the output folder already holds (--resume)"));
  progress_ = new QProgressBar(this);
  progress_->setObjectName("batch.progress");
  progress_->setRange(0, 1);
  progress_->setValue(0);
  progress_->setFormat("%v/%m");
  progress_->setMinimumWidth(60);
  progress_->hide();  // until a batch runs
  bar->addWidget(openButton_);
  bar->addWidget(runButton_);
  bar->addWidget(jobs_);
  bar->addWidget(resume_);
  bar->addWidget(cancelButton_);
  bar->addWidget(progress_, 1);
  bar->addStretch();
  layout->addLayout(bar);

  // The folder and the last message take what width there is, and never
  // widen the dock (paths and tasp's lines are long): tooltips hold them whole.
  auto* line = new QHBoxLayout;
  folderLabel_ = new QLabel(tr("No results open"), this);
  folderLabel_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  progressLabel_ = new QLabel(this);
  for (QLabel* l : {folderLabel_, progressLabel_})
    l->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  line->addWidget(folderLabel_, 1);
  line->addWidget(progressLabel_, 2);
  layout->addLayout(line);

  auto makeTable = [this](QStandardItemModel*& model, const QStringList& headers) {
    model = new QStandardItemModel(0, static_cast<int>(headers.size()), this);
    model->setHorizontalHeaderLabels(headers);
    model->setSortRole(kSortRole);
    auto* view = new QTableView(this);
    view->setModel(model);
    view->setSelectionBehavior(QAbstractItemView::SelectRows);
    view->setSelectionMode(QAbstractItemView::SingleSelection);
    view->verticalHeader()->hide();
    view->verticalHeader()->setDefaultSectionSize(view->fontMetrics().height() + 6);
    view->horizontalHeader()->setStretchLastSection(true);
    // Rows stay in the report's order until a header is clicked.
    view->horizontalHeader()->setSortIndicator(-1, Qt::AscendingOrder);
    view->setSortingEnabled(true);
    return view;
  };
  summary_ = makeTable(summaryModel_,
                       {tr("Project"), tr("Settings"), tr("Runs"), tr("Solved"), tr("Median (s)"),
                        tr("IQR (s)"), tr("p90 (s)"), tr("Length"), tr("Attempts"), tr("Learned")});
  summary_->setObjectName("batch.summary");
  runs_ = makeTable(runsModel_, {tr("Id"), tr("Project"), tr("Seed"), tr("Settings"), tr("Status"),
                                 tr("Time (s)"), tr("Length"), tr("Message")});
  runs_->setObjectName("batch.runs");
  runs_->setToolTip(tr("Double-click a run to open its kept plan"));
  tabs_ = new QTabWidget(this);
  tabs_->addTab(summary_, tr("Summary"));
  tabs_->addTab(runs_, tr("Runs"));
  // The same plots as `tasp batch report --html` (one colour per setting
  // in all three).
  for (const auto& [name, title] : {std::pair{"batch.plot.times", tr("Times")},
                                    std::pair{"batch.plot.solved", tr("Solved within")},
                                    std::pair{"batch.plot.length", tr("Time vs length")}}) {
    auto* view = new QChartView(this);
    view->setObjectName(name);
    view->setRenderHint(QPainter::Antialiasing);
    view->setMinimumSize(200, 150);
    plots_.push_back(view);
    tabs_->addTab(view, title);
  }
  layout->addWidget(tabs_, 1);

  connect(openButton_, &QPushButton::clicked, this, &BatchPanel::chooseResults);
  connect(runButton_, &QPushButton::clicked, this, &BatchPanel::chooseBatch);
  connect(cancelButton_, &QPushButton::clicked, this, &BatchPanel::cancel);
  connect(runs_, &QTableView::doubleClicked, this,
          [this](const QModelIndex& index) { activateRun(index.row()); });

  process_ = new QProcess(this);
  process_->setProcessChannelMode(QProcess::MergedChannels);
  connect(process_, &QProcess::readyRead, this, &BatchPanel::onOutput);
  connect(process_, &QProcess::finished, this, [this](int code, QProcess::ExitStatus status) {
    onFinished(code, status == QProcess::CrashExit);
  });
  connect(process_, &QProcess::errorOccurred, this, [this](QProcess::ProcessError e) {
    if (e != QProcess::FailedToStart) return;
    setRunning(false);
    say(tr("Cannot start %1: %2").arg(tasp_, process_->errorString()));
    Q_EMIT batchFinished(-1);
  });
}

BatchPanel::~BatchPanel() {
  // A batch still running when the studio closes is stopped as Cancel
  // stops it, so its runs do not outlive the window.
  if (running()) {
    cancel();
    if (!process_->waitForFinished(15000)) process_->kill();
    process_->waitForFinished(3000);
  }
}

void BatchPanel::setJobs(int jobs) { jobs_->setValue(jobs); }
void BatchPanel::setResume(bool on) { resume_->setChecked(on); }
bool BatchPanel::running() const { return process_->state() != QProcess::NotRunning; }

void BatchPanel::say(const QString& text) {
  progressLabel_->setText(text.left(120));
  progressLabel_->setToolTip(text);
  Q_EMIT statusMessage(text);
}

void BatchPanel::chooseResults() {
  const QString dir = QFileDialog::getExistingDirectory(this, tr("Open Batch Results"), folder_);
  if (!dir.isEmpty()) openResults(dir);
}

void BatchPanel::chooseBatch() {
  const QString f = QFileDialog::getOpenFileName(this, tr("Run Batch"), batchFile_,
                                                 tr("Batch files (*.yaml *.yml)"));
  if (!f.isEmpty()) runBatch(f);
}

bool BatchPanel::openResults(const QString& path) {
  QFileInfo fi(path);
  const QString dir = fi.isDir() ? fi.absoluteFilePath() : fi.absolutePath();
  if (!QFileInfo(dir + "/results.jsonl").isFile()) {
    say(tr("%1 holds no results.jsonl").arg(dir));
    return false;
  }
  folder_ = dir;
  folderLabel_->setText(dir);
  folderLabel_->setToolTip(dir);
  refresh();
  return true;
}

void BatchPanel::refresh() {
  if (folder_.isEmpty()) return;
  const batch::ResultsFile rf = batch::readResults((folder_ + "/results.jsonl").toStdString());
  const std::vector<batch::ReportRow> rows = batch::reportRows(rf.records);

  summaryModel_->removeRows(0, summaryModel_->rowCount());
  for (const batch::ReportRow& r : rows) {
    const bool any = r.solved > 0;
    QStringList learned;
    for (const auto& [fact, n] : r.learned) learned << fromStd(fact) + " x" + QString::number(n);
    QList<QStandardItem*> row{textItem(fromStd(r.label)),
                              textItem(fromStd(r.settings)),
                              numberItem(static_cast<double>(r.runs), 0),
                              numberItem(static_cast<double>(r.solved), 0),
                              numberItem(r.median, 3, any),
                              numberItem(r.iqr, 3, any),
                              numberItem(r.p90, 3, any),
                              numberItem(r.medianLength, 1, any),
                              numberItem(r.medianAttempts, 1),
                              textItem(learned.isEmpty() ? QString("-") : learned.join(", "))};
    row.front()->setToolTip(fromStd(r.project));
    if (r.solved == 0)
      colourRow(row, kFailed);
    else if (r.solved < r.runs)
      colourRow(row, kPartly);
    summaryModel_->appendRow(row);
  }

  runsModel_->removeRows(0, runsModel_->rowCount());
  for (const batch::RunRecord& r : rf.records) {
    const bool ok = r.status == batch::RunStatus::Ok;
    const double time = r.total ? *r.total : r.wallSeconds;
    QList<QStandardItem*> row{textItem(fromStd(r.id)),
                              textItem(fromStd(r.label)),
                              numberItem(static_cast<double>(r.seed), 0),
                              textItem(settingsText(r.settings)),
                              textItem(batch::toString(r.status)),
                              numberItem(time, 3),
                              numberItem(r.planLength ? static_cast<double>(*r.planLength) : 0, 0,
                                         r.planLength.has_value()),
                              textItem(fromStd(r.message))};
    QString tip = fromStd(r.project);
    if (r.exitCode) tip += tr("\nexit code %1").arg(*r.exitCode);
    if (r.signal) tip += tr("\nsignal %1").arg(r.signal);
    tip += tr("\npeak memory %1 MiB, wall %2 s")
               .arg(static_cast<double>(r.peakMemoryKb) / 1024, 0, 'f', 1)
               .arg(r.wallSeconds, 0, 'f', 2);
    if (!r.message.empty()) tip += "\n" + fromStd(r.message);
    for (QStandardItem* item : row) item->setToolTip(tip);
    // What activateRun needs, whatever the sorting.
    row.front()->setData(fromStd(r.project), Qt::UserRole + 1);
    row.front()->setData(fromStd(r.kind), Qt::UserRole + 2);
    if (!ok) colourRow(row, kFailed);
    runsModel_->appendRow(row);
  }
  // setChart passes the new chart to the view and gives the old one back.
  auto show = [](QChartView* view, std::unique_ptr<QChart> chart) {
    QChart* old = view->chart();
    view->setChart(chart.release());
    delete old;
  };
  show(plots_[0], report_plots::makeTimeDistributionChart(rf.records));
  show(plots_[1], report_plots::makeSuccessRateChart(rf.records));
  show(plots_[2], report_plots::makeTimeAgainstLengthChart(rf.records));
  for (QTableView* view : {summary_, runs_}) {
    const int section = view->horizontalHeader()->sortIndicatorSection();
    if (section >= 0) view->sortByColumn(section, view->horizontalHeader()->sortIndicatorOrder());
    view->resizeColumnsToContents();
  }
  if (!rf.errors.empty())
    say(tr("%1 lines of results.jsonl could not be read; the first: %2")
            .arg(rf.errors.size())
            .arg(fromStd(rf.errors.front())));
}

bool BatchPanel::runBatch(const QString& batchFile) {
  if (running()) {
    say(tr("A batch is running; cancel it first"));
    return false;
  }
  if (tasp_.isEmpty()) {
    say(tr("No tasp binary found beside the studio or on PATH"));
    return false;
  }
  // The batch file is read here too, for its output folder and so that its
  // errors show at once (located, as tasp prints them).
  const batch::LoadedBatch lb = batch::loadBatchFile(batchFile.toStdString(), choiceNames);
  if (!lb.file) {
    say(fromStd(lb.diagnostics.formatAll()).trimmed());
    return false;
  }
  batchFile_ = batchFile;
  const QString out = fromStd(lb.file->output);
  const std::vector<batch::Run> runs = batch::expandRuns(*lb.file);
  total_ = static_cast<int>(runs.size());
  if (resume_->isChecked()) {
    std::set<std::string> recorded;
    for (const auto& r : batch::readResults((out + "/results.jsonl").toStdString()).records)
      recorded.insert(r.id);
    for (const batch::Run& r : runs) total_ -= recorded.count(r.id) ? 1 : 0;
  }
  done_ = 0;
  pending_.clear();
  lastLine_.clear();
  cancelled_ = false;
  folder_ = out;
  folderLabel_->setText(tr("%1 (running %2)").arg(out, batchFile));
  folderLabel_->setToolTip(folderLabel_->text());
  summaryModel_->removeRows(0, summaryModel_->rowCount());
  runsModel_->removeRows(0, runsModel_->rowCount());
  if (QFileInfo(out + "/results.jsonl").isFile()) refresh();
  progress_->setRange(0, std::max(1, total_));
  progress_->setValue(0);
  progress_->show();
  QStringList args{"batch",       "run", batchFile, "-j", QString::number(jobs_->value()),
                   "--keep-plans"};
  if (resume_->isChecked()) args << "--resume";
  setRunning(true);
  say(tr("Running %1 runs of %2").arg(total_).arg(QFileInfo(batchFile).fileName()));
  process_->start(tasp_, args);
  return true;
}

void BatchPanel::cancel() {
  if (!running() || process_->processId() <= 0) return;
  ::kill(static_cast<pid_t>(process_->processId()), SIGINT);
  cancelled_ = true;
  say(tr("Stopping the batch..."));
}

void BatchPanel::setRunning(bool on) {
  runButton_->setEnabled(!on);
  openButton_->setEnabled(!on);
  cancelButton_->setEnabled(on);
  jobs_->setEnabled(!on);
  resume_->setEnabled(!on);
}

void BatchPanel::onOutput() {
  pending_ += QString::fromLocal8Bit(process_->readAll());
  // Plain lines (stderr is not a terminal): "tasp batch: [3/6] ID STATUS 1.23 s".
  static const QRegularExpression progressLine(R"(^tasp batch: \[(\d+)/(\d+)\] )");
  bool finishedRun = false;
  for (int nl = static_cast<int>(pending_.indexOf('\n')); nl >= 0;
       nl = static_cast<int>(pending_.indexOf('\n'))) {
    const QString line = pending_.left(nl).trimmed();
    pending_.remove(0, nl + 1);
    if (line.isEmpty()) continue;
    if (const auto m = progressLine.match(line); m.hasMatch()) {
      done_ = m.captured(1).toInt();
      total_ = m.captured(2).toInt();
      progress_->setRange(0, std::max(1, total_));
      progress_->setValue(done_);
      finishedRun = true;
    } else {
      lastLine_ = line;
    }
    say(line);
  }
  if (finishedRun) refresh();
}

void BatchPanel::onFinished(int exitCode, bool crashed) {
  onOutput();
  setRunning(false);
  folderLabel_->setText(folder_);
  folderLabel_->setToolTip(folder_);
  refresh();
  if (crashed)
    say(tr("tasp batch run ended abnormally; the recorded runs are shown"));
  else if (exitCode != 0 && cancelled_)
    say(tr("Batch stopped after %1 of %2 runs; Resume runs the rest").arg(done_).arg(total_));
  else if (exitCode != 0)
    say(tr("tasp batch run failed (exit %1): %2").arg(exitCode).arg(lastLine_));
  Q_EMIT batchFinished(crashed ? -1 : exitCode);
}

void BatchPanel::activateRun(int modelRow) {
  if (modelRow < 0 || modelRow >= runsModel_->rowCount()) return;
  QStandardItem* first = runsModel_->item(modelRow, kRunIdColumn);
  const QString id = first->text();
  const QString project = first->data(Qt::UserRole + 1).toString();
  const QString kind = first->data(Qt::UserRole + 2).toString();
  const QString runDir = folder_ + "/runs/" + id;
  if (kind == "pddl") {
    say(tr("Run %1 is a PDDL task: it has no motions to show (its plan: %2/plan.txt)")
            .arg(id, runDir));
    return;
  }
  const QString plan = runDir + "/plan.json";
  if (!QFileInfo(plan).isFile()) {
    say(tr("Run %1 kept no plan (%2 missing: the batch ran without keep_plans, or the run "
           "found none)")
            .arg(id, QDir::toNativeSeparators(plan)));
    return;
  }
  Q_EMIT planRequested(project, plan, id);
}

}  // namespace tasp::widgets
