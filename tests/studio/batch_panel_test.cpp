// The Batch panel (widgets/BatchPanel, issue 19): a results folder shown as
// core/batch reports it, a small batch run from the panel as a `tasp`
// child process, Cancel (SIGINT) leaving only whole result lines and
// Resume finishing the rest, and a double-click opening a run's kept plan
// in the window's timeline.
#include <signal.h>

#include <QAbstractItemView>
#include <QChart>
#include <QChartView>
#include <QFile>
#include <QHeaderView>
#include <QProcess>
#include <QSignalSpy>
#include <QStandardItemModel>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTabWidget>
#include <QTableView>
#include <QTemporaryDir>
#include <QtTest>
#include <set>

#include "main_window.hpp"
#include "tasp/batch/report.hpp"
#include "tasp/batch/report_series.hpp"
#include "tasp/batch/run_record.hpp"
#include "tasp/tamp/tamp.hpp"
#include "tasp/widgets/batch_panel.hpp"
#include "tasp/widgets/timeline.hpp"

using tasp::studio::MainWindow;
using tasp::widgets::BatchPanel;
namespace batch = tasp::batch;

namespace {

const QString kProjects = TASP_PROJECTS;
const QString kFixed = QString(TASP_TEST_DATA) + "/batch/fixed";
constexpr int kCancelled = 22;  // tasp's exit code after SIGINT (README, "Exit codes")

// The summary table's columns, as BatchPanel lays them out.
enum Summary { SProject, SSettings, SRuns, SSolved, SMedian, SIqr, SP90, SLength, SAttempts };
enum Runs { RId, RProject, RSeed, RSettings, RStatus, RTime, RLength };

QString cell(const QStandardItemModel* m, int row, int col) { return m->item(row, col)->text(); }
double sortValue(const QStandardItemModel* m, int row, int col) {
  return m->item(row, col)->data(Qt::UserRole).toDouble();
}
bool coloured(const QStandardItemModel* m, int row) {
  return m->item(row, 0)->background().style() != Qt::NoBrush;
}

void write(const QString& path, const QString& text) {
  QFile f(path);
  QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
  f.write(text.toUtf8());
}

QString batchText(const QStringList& projects, const QString& seeds) {
  QString t = "projects:\n";
  for (const QString& p : projects) t += "  - " + kProjects + "/" + p + "\n";
  return t + "seeds: " + seeds + "\ntime_limit: 120\noutput: out\n";
}

int rowOf(const QStandardItemModel* m, const QString& id) {
  for (int r = 0; r < m->rowCount(); ++r)
    if (cell(m, r, RId) == id) return r;
  return -1;
}

}  // namespace

class BatchPanelTest : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName("tasp-test");
    QCoreApplication::setApplicationName("tasp-studio-batch-panel-test");
    QSettings().clear();
  }

  // The tables hold what `tasp batch report` computes from the same file.
  void aResultsFolderShowsTheReportAndTheRuns() {
    BatchPanel panel;
    panel.resize(1100, 360);
    panel.show();
    QVERIFY(panel.openResults(kFixed));
    const batch::ResultsFile rf = batch::readResults((kFixed + "/results.jsonl").toStdString());
    QVERIFY(rf.errors.empty());
    const auto rows = batch::reportRows(rf.records);
    const QStandardItemModel* s = panel.summaryModel();
    QCOMPARE(s->rowCount(), static_cast<int>(rows.size()));
    for (int i = 0; i < s->rowCount(); ++i) {
      const batch::ReportRow& r = rows[static_cast<std::size_t>(i)];
      QCOMPARE(cell(s, i, SProject), QString::fromStdString(r.label));
      QCOMPARE(cell(s, i, SSettings), QString::fromStdString(r.settings));
      QCOMPARE(cell(s, i, SRuns).toULongLong(), r.runs);
      QCOMPARE(cell(s, i, SSolved).toULongLong(), r.solved);
      if (r.solved == 0) {
        QCOMPARE(cell(s, i, SMedian), QString("-"));
        QCOMPARE(cell(s, i, SLength), QString("-"));
      } else {
        QCOMPARE(cell(s, i, SMedian).toDouble(), r.median);
        QCOMPARE(cell(s, i, SIqr).toDouble(), r.iqr);
        QCOMPARE(cell(s, i, SP90).toDouble(), r.p90);
        QCOMPARE(cell(s, i, SLength).toDouble(), r.medianLength);
      }
      QCOMPARE(cell(s, i, SAttempts).toDouble(), r.medianAttempts);
      QCOMPARE(coloured(s, i), r.solved < r.runs);
    }
    // One row a run: the earlier record of a resumed id is replaced.
    const QStandardItemModel* runs = panel.runsModel();
    QCOMPARE(runs->rowCount(), static_cast<int>(rf.records.size()));
    for (const QStandardItemModel* m : {s, runs})
      for (int c = 0; c < m->columnCount(); ++c)
        QVERIFY2(m->horizontalHeaderItem(c) && !m->horizontalHeaderItem(c)->text().isEmpty() &&
                     m->horizontalHeaderItem(c)->text() != QString::number(c + 1),
                 "a column without a header");
    QVERIFY(rf.records.size() < 11u);  // the file has 11 lines, one id twice
    for (const batch::RunRecord& r : rf.records) {
      const int row = rowOf(runs, QString::fromStdString(r.id));
      QVERIFY2(row >= 0, r.id.c_str());
      QCOMPARE(cell(runs, row, RStatus), QString(batch::toString(r.status)));
      QCOMPARE(cell(runs, row, RSeed).toULongLong(), r.seed);
      QCOMPARE(coloured(runs, row), r.status != batch::RunStatus::Ok);
      if (r.planLength) QCOMPARE(cell(runs, row, RLength).toULongLong(), *r.planLength);
      QCOMPARE(sortValue(runs, row, RTime), r.total ? *r.total : r.wallSeconds);
    }
    // Sortable: by time, longest first.
    panel.runsTable()->sortByColumn(RTime, Qt::DescendingOrder);
    for (int i = 1; i < runs->rowCount(); ++i)
      QVERIFY(sortValue(runs, i - 1, RTime) >= sortValue(runs, i, RTime));

    // The report's three plots, from the same records: one series per
    // setting in the success-rate and length plots, a box series per
    // setting in the time plot.
    std::size_t withSolved = 0;
    const auto series = batch::seriesBySetting(rf.records);
    for (const auto& ss : series) withSolved += ss.solved.empty() ? 0 : 1;
    QVERIFY(series.size() >= 2u);
    for (const char* name : {"batch.plot.times", "batch.plot.solved", "batch.plot.length"}) {
      auto* view = panel.findChild<QChartView*>(name);
      QVERIFY2(view && view->chart(), name);
      QVERIFY2(!view->chart()->title().isEmpty(), name);
      const auto n = static_cast<std::size_t>(view->chart()->series().size());
      QVERIFY2(n >= withSolved && n <= series.size(), name);
    }
    panel.tabs()->setCurrentIndex(3);
    QVERIFY(panel.grab().save(QString(TASP_ARTIFACTS) + "/batch_panel_plot_solved.png"));
    panel.tabs()->setCurrentIndex(0);
    QVERIFY(panel.grab().save(QString(TASP_ARTIFACTS) + "/batch_panel_summary.png"));
    panel.tabs()->setCurrentIndex(1);
    QVERIFY(panel.grab().save(QString(TASP_ARTIFACTS) + "/batch_panel_runs.png"));

    // The fixed folder kept no plans: a double-click says so.
    QSignalSpy said(&panel, &BatchPanel::statusMessage);
    QSignalSpy plan(&panel, &BatchPanel::planRequested);
    panel.activateRun(rowOf(runs, "001-alpha-s1-m1"));
    QCOMPARE(plan.count(), 0);
    QVERIFY(!said.isEmpty());
    QVERIFY2(said.last().first().toString().contains("kept no plan"),
             qPrintable(said.last().first().toString()));
  }

  void aBatchFileWithAnErrorRunsNothingAndSaysWhere() {
    QTemporaryDir dir;
    write(dir.filePath("b.yaml"), batchText({"panda-sussman"}, "[1, 9..3]"));
    BatchPanel panel;
    panel.setTaspExecutable(TASP_CLI);
    QSignalSpy said(&panel, &BatchPanel::statusMessage);
    QVERIFY(!panel.runBatch(dir.filePath("b.yaml")));
    QVERIFY(!panel.running());
    QVERIFY(!said.isEmpty());
    const QString msg = said.last().first().toString();
    QVERIFY2(msg.contains("b.yaml:3:") && msg.contains("error"), qPrintable(msg));
    QVERIFY(!QFileInfo::exists(dir.filePath("out")));
  }

  // A tiny batch from the panel, then a double-click on a run: its plan on
  // the timeline, its project open.
  void aTinyBatchRunsAndADoubleClickOpensARunsPlan() {
    QTemporaryDir dir;
    write(dir.filePath("b.yaml"), batchText({"panda-sussman"}, "[1, 2]"));
    MainWindow w;
    w.resize(1400, 900);
    w.show();
    BatchPanel* panel = w.batchPanel();
    QVERIFY(panel);
    panel->setTaspExecutable(TASP_CLI);
    panel->setJobs(2);
    QSignalSpy finished(panel, &BatchPanel::batchFinished);
    QVERIFY(panel->runBatch(dir.filePath("b.yaml")));
    QVERIFY(panel->running());
    QVERIFY(finished.wait(300000));
    QCOMPARE(finished.first().first().toInt(), 0);
    QVERIFY(!panel->running());
    QCOMPARE(panel->done(), 2);
    QCOMPARE(panel->total(), 2);

    const batch::ResultsFile rf =
        batch::readResults(dir.filePath("out/results.jsonl").toStdString());
    QVERIFY(rf.errors.empty());
    QCOMPARE(rf.records.size(), 2u);
    QStandardItemModel* runs = panel->runsModel();
    QCOMPARE(runs->rowCount(), 2);
    QCOMPARE(panel->summaryModel()->rowCount(), 1);  // one project, the project's settings
    std::set<QString> seeds;
    for (int i = 0; i < runs->rowCount(); ++i) seeds.insert(cell(runs, i, RSeed));
    QCOMPARE(seeds, (std::set<QString>{"1", "2"}));

    const batch::RunRecord* solved = nullptr;
    for (const auto& r : rf.records)
      if (r.status == batch::RunStatus::Ok && r.planLength) solved = &r;
    QVERIFY2(solved, "panda-sussman solves with seed 1 or 2");
    const int row = rowOf(runs, QString::fromStdString(solved->id));
    QVERIFY(row >= 0);

    // A real double-click on the row in the Runs tab.
    panel->tabs()->setCurrentIndex(1);
    QTableView* view = panel->runsTable();
    QTRY_VERIFY(view->isVisible());
    const QRect cellRect = view->visualRect(runs->index(row, RId));
    QVERIFY(cellRect.isValid());
    // (QAbstractItemView takes a double-click on the index the press was on.)
    QTest::mousePress(view->viewport(), Qt::LeftButton, {}, cellRect.center());
    QTest::mouseDClick(view->viewport(), Qt::LeftButton, {}, cellRect.center());
    QTRY_VERIFY2(w.timeline()->plan(), qPrintable(w.statusBar()->currentMessage()));
    QCOMPARE(w.timeline()->plan()->actions.size(), *solved->planLength);
    QCOMPARE(QFileInfo(w.projectPath()).canonicalFilePath(),
             QFileInfo(QString::fromStdString(solved->project)).canonicalFilePath());
    QVERIFY(w.runStatus().contains(QString::fromStdString(solved->id)));
    QVERIFY(w.grab().save(QString(TASP_ARTIFACTS) + "/batch_panel_window.png"));

    // A kept plan that is not a plan: the status bar says which file and why.
    const batch::RunRecord& other = rf.records[rf.records[0].id == solved->id ? 1 : 0];
    const QString otherPlan =
        dir.filePath("out/runs/" + QString::fromStdString(other.id) + "/plan.json");
    write(otherPlan, "{\"schema\": \"tasp.refined-plan/2\"}");
    panel->activateRun(rowOf(runs, QString::fromStdString(other.id)));
    QVERIFY2(w.statusBar()->currentMessage().contains(otherPlan),
             qPrintable(w.statusBar()->currentMessage()));

    // Again into the same folder without Resume: tasp refuses, and the
    // panel says tasp's reason, not that the batch was stopped.
    finished.clear();
    QSignalSpy said(panel, &BatchPanel::statusMessage);
    QVERIFY(panel->runBatch(dir.filePath("b.yaml")));
    QVERIFY(finished.wait(60000));
    QVERIFY(finished.first().first().toInt() != 0);
    QVERIFY(!said.isEmpty());
    QVERIFY2(said.last().first().toString().contains("--resume"),
             qPrintable(said.last().first().toString()));
    QCOMPARE(batch::readResults(dir.filePath("out/results.jsonl").toStdString()).records.size(),
             2u);
  }

  // Cancel mid-batch: tasp stops (SIGINT), the results file holds whole
  // lines only, and Resume runs exactly the missing ones.
  void cancelStopsTheBatchAndResumeFinishesIt() {
    QTemporaryDir dir;
    write(dir.filePath("b.yaml"), batchText({"panda-sussman", "obstacle-first"}, "1..3"));
    BatchPanel panel;
    panel.show();
    panel.setTaspExecutable(TASP_CLI);
    panel.setJobs(1);
    QSignalSpy finished(&panel, &BatchPanel::batchFinished);
    QVERIFY(panel.runBatch(dir.filePath("b.yaml")));
    QCOMPARE(panel.total(), 6);
    QTRY_VERIFY_WITH_TIMEOUT(panel.done() >= 1 || !panel.running(), 200000);
    QVERIFY2(panel.running(), "the batch ended before it could be cancelled");
    const auto pid = panel.process()->processId();
    QVERIFY(pid > 0);
    panel.cancel();
    QVERIFY(finished.wait(60000));
    QCOMPARE(finished.first().first().toInt(), kCancelled);
    QCOMPARE(panel.process()->state(), QProcess::NotRunning);
    QVERIFY2(::kill(static_cast<pid_t>(pid), 0) != 0, "the tasp process is still there");

    QFile f(dir.filePath("out/results.jsonl"));
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QByteArray text = f.readAll();
    QVERIFY(text.endsWith('\n'));
    const batch::ResultsFile first =
        batch::readResults(dir.filePath("out/results.jsonl").toStdString());
    QVERIFY(first.errors.empty());
    QVERIFY(!first.records.empty());
    QVERIFY2(first.records.size() < 6u, "the batch must still have been running when stopped");
    QCOMPARE(static_cast<qsizetype>(first.records.size()), text.count('\n'));
    QCOMPARE(panel.runsModel()->rowCount(), static_cast<int>(first.records.size()));

    finished.clear();
    panel.setResume(true);
    QVERIFY(panel.runBatch(dir.filePath("b.yaml")));
    QCOMPARE(panel.total(), 6 - static_cast<int>(first.records.size()));
    QVERIFY(finished.wait(300000));
    QCOMPARE(finished.first().first().toInt(), 0);
    const batch::ResultsFile all =
        batch::readResults(dir.filePath("out/results.jsonl").toStdString());
    QCOMPARE(all.records.size(), 6u);
    std::set<std::string> ids;
    for (const auto& r : all.records) ids.insert(r.id);
    QCOMPARE(ids.size(), 6u);
    QCOMPARE(panel.runsModel()->rowCount(), 6);
  }
};

QTEST_MAIN(BatchPanelTest)
#include "batch_panel_test.moc"
