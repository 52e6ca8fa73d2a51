// See run_history.hpp.
#include "tasp/widgets/run_history.hpp"

#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QPushButton>
#include <QSplitter>
#include <QTableWidget>
#include <QTreeWidget>
#include <QVBoxLayout>

#include "tasp/project/planner_options.hpp"

namespace tasp::widgets {

namespace {

enum Column {
  Number,
  Finished,
  Project,
  Seed,
  Outcome,
  Actions,
  Motion,
  Planning,
  Learned,
  Verified
};

QString outcomeOf(const RunOutcome& o) {
  return QString::fromUtf8(tamp::toString(o.result->status));
}

QString verdictOf(const RunOutcome& o) {
  if (!o.verification) return QObject::tr("no plan");
  if (o.verification->valid) return QObject::tr("valid");
  return QObject::tr("%n failure(s)", nullptr, static_cast<int>(o.verification->failures.size()));
}

QString learnedOf(const RunOutcome& o) {
  QStringList facts;
  if (o.result->plan)
    for (const auto& f : o.result->plan->learnedFacts) facts << QString::fromStdString(f);
  else
    for (const auto& f : o.result->log.learned) facts << QString::fromStdString(f.fact);
  return facts.join(' ');
}

QString taskPlanOf(const RunOutcome& o) {
  QStringList actions;
  if (o.result->plan)
    for (const auto& a : o.result->plan->actions) actions << QString::fromStdString(a.text());
  return actions.join(' ');
}

}  // namespace

std::vector<RunDifference> compareRuns(const RunHistoryEntry& first,
                                       const RunHistoryEntry& second) {
  const RunOutcome& a = first.outcome;
  const RunOutcome& b = second.outcome;
  std::vector<RunDifference> rows;
  auto row = [&](const QString& property, const QString& x, const QString& y) {
    rows.push_back({property, x, y});
  };
  row(QObject::tr("run"), QString::number(a.record.number), QString::number(b.record.number));
  row(QObject::tr("project"), first.projectFile, second.projectFile);
  row(QObject::tr("outcome"), outcomeOf(a), outcomeOf(b));
  auto actions = [](const RunOutcome& o) {
    return o.result->plan ? QString::number(o.result->plan->actions.size()) : QString("-");
  };
  row(QObject::tr("actions"), actions(a), actions(b));
  auto motion = [](const RunOutcome& o) {
    return o.result->plan ? QString::number(o.result->plan->duration, 'f', 2) : QString("-");
  };
  row(QObject::tr("motion (s)"), motion(a), motion(b));
  row(QObject::tr("planning time (s)"), QString::number(a.seconds, 'f', 2),
      QString::number(b.seconds, 'f', 2));
  row(QObject::tr("task plans tried"), QString::number(a.result->log.taskPlans.size()),
      QString::number(b.result->log.taskPlans.size()));
  row(QObject::tr("learned facts"), learnedOf(a), learnedOf(b));
  row(QObject::tr("verifier"), verdictOf(a), verdictOf(b));
  row(QObject::tr("plan"), taskPlanOf(a), taskPlanOf(b));
  for (const auto& option : project::plannerOptions())
    row(QObject::tr("setting %1").arg(QString::fromStdString(option.key)),
        QString::fromStdString(project::optionValue(a.record.settings, option.key)),
        QString::fromStdString(project::optionValue(b.record.settings, option.key)));
  return rows;
}

RunHistory::RunHistory(QWidget* parent) : QWidget(parent) {
  setObjectName("runHistory");
  table_ = new QTreeWidget(this);
  table_->setRootIsDecorated(false);
  table_->setSelectionMode(QAbstractItemView::ExtendedSelection);
  table_->setHeaderLabels({tr("#"), tr("Finished"), tr("Project"), tr("Seed"), tr("Outcome"),
                           tr("Actions"), tr("Motion (s)"), tr("Planning (s)"), tr("Learned"),
                           tr("Verifier")});
  comparison_ = new QTableWidget(0, 3, this);
  comparison_->setHorizontalHeaderLabels({tr("Property"), tr("Run"), tr("Run")});
  comparison_->horizontalHeader()->setStretchLastSection(true);
  comparison_->verticalHeader()->hide();
  comparison_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  comparison_->hide();

  open_ = new QPushButton(tr("Open"), this);
  open_->setToolTip(tr("Show the selected run's plan in the timeline and 3D view"));
  compare_ = new QPushButton(tr("Compare"), this);
  compare_->setToolTip(tr("Compare the two selected runs side by side"));
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(open_);
  buttons->addWidget(compare_);
  buttons->addStretch(1);
  auto* split = new QSplitter(Qt::Vertical, this);
  split->addWidget(table_);
  split->addWidget(comparison_);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addLayout(buttons);
  layout->addWidget(split, 1);

  connect(table_, &QTreeWidget::itemSelectionChanged, this, &RunHistory::updateButtons);
  connect(table_, &QTreeWidget::itemActivated, this, [this](QTreeWidgetItem* item) {
    Q_EMIT openRequested(table_->indexOfTopLevelItem(item));
  });
  connect(open_, &QPushButton::clicked, this, [this] {
    const auto s = selected();
    if (s.size() == 1) Q_EMIT openRequested(s.front());
  });
  connect(compare_, &QPushButton::clicked, this, [this] {
    const auto s = selected();
    if (s.size() == 2) compare(s[0], s[1]);
  });
  updateButtons();
}

void RunHistory::add(const RunOutcome& outcome, const QString& projectFile) {
  entries_.push_back({outcome, projectFile, QDateTime::currentDateTime()});
  const auto& e = entries_.back();
  const auto& plan = outcome.result->plan;
  auto* item = new QTreeWidgetItem(table_);
  item->setText(Number, QString::number(outcome.record.number));
  item->setText(Finished, e.finished.toString("HH:mm:ss"));
  item->setText(Project, QFileInfo(QFileInfo(projectFile).absolutePath()).fileName());
  item->setToolTip(Project, projectFile);
  item->setText(Seed, QString::number(outcome.record.settings.seed));
  item->setText(Outcome, outcomeOf(outcome));
  item->setToolTip(Outcome, QString::fromStdString(outcome.result->reason));
  item->setText(Actions, plan ? QString::number(plan->actions.size()) : QString("-"));
  item->setText(Motion, plan ? QString::number(plan->duration, 'f', 1) : QString("-"));
  item->setText(Planning, QString::number(outcome.seconds, 'f', 2));
  item->setText(Learned, learnedOf(outcome));
  item->setText(Verified, verdictOf(outcome));
  QStringList settings;
  for (const auto& option : project::plannerOptions())
    settings << QString::fromStdString(option.key + ": " +
                                       project::optionValue(outcome.record.settings, option.key));
  item->setToolTip(Number, settings.join('\n'));
  table_->scrollToItem(item);
}

std::vector<int> RunHistory::selected() const {
  std::vector<int> rows;
  for (int i = 0; i < table_->topLevelItemCount(); ++i)
    if (table_->topLevelItem(i)->isSelected()) rows.push_back(i);
  return rows;
}

void RunHistory::select(const std::vector<int>& indices) {
  table_->clearSelection();
  for (int i : indices)
    if (auto* item = table_->topLevelItem(i)) item->setSelected(true);
}

void RunHistory::compare(int first, int second) {
  if (first < 0 || second < 0 || first >= count() || second >= count()) return;
  const auto rows = compareRuns(entry(first), entry(second));
  comparison_->setRowCount(static_cast<int>(rows.size()));
  comparison_->setHorizontalHeaderLabels({tr("Property"),
                                          tr("Run %1").arg(entry(first).outcome.record.number),
                                          tr("Run %1").arg(entry(second).outcome.record.number)});
  for (int r = 0; r < static_cast<int>(rows.size()); ++r) {
    const auto& d = rows[static_cast<std::size_t>(r)];
    const QString cells[] = {d.property, d.first, d.second};
    for (int c = 0; c < 3; ++c) {
      auto* cell = new QTableWidgetItem(cells[c]);
      cell->setToolTip(cells[c]);
      if (d.differs()) {
        QFont bold = cell->font();
        bold.setBold(true);
        cell->setFont(bold);
      }
      comparison_->setItem(r, c, cell);
    }
  }
  comparison_->resizeColumnToContents(0);
  comparison_->show();
}

void RunHistory::updateButtons() {
  const auto s = selected();
  open_->setEnabled(s.size() == 1 && entry(s.front()).outcome.result->plan.has_value());
  compare_->setEnabled(s.size() == 2);
}

}  // namespace tasp::widgets
