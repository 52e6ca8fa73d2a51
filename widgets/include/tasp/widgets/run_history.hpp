#pragma once
// The Runs panel: every run of this session, newest last, with what it ran
// on (project, seed, the planner settings) and what came of it (outcome,
// actions, seconds of motion, planning time, learned facts, the verifier's
// verdict). Open shows an earlier run's plan again (the window puts it in
// the timeline and 3D view); Compare puts two runs side by side, one row per
// property, the rows that differ marked.
#include <QDateTime>
#include <QString>
#include <QWidget>
#include <vector>

#include "tasp/widgets/plan_runner.hpp"

class QTableWidget;
class QTreeWidget;
class QPushButton;

namespace tasp::widgets {

struct RunHistoryEntry {
  RunOutcome outcome;
  QString projectFile;  // absolute path of the project file it ran on
  QDateTime finished;
};

// One row of a comparison: the property, its value in each run.
struct RunDifference {
  QString property;  // "seed", "actions", "learned facts", "setting time_limit", ...
  QString first, second;
  [[nodiscard]] bool differs() const { return first != second; }
};

// Every property of two runs worth comparing, in a fixed order: outcome,
// actions, seconds of motion, planning time, learned facts, verifier, the
// task plan's actions, then each planner setting.
std::vector<RunDifference> compareRuns(const RunHistoryEntry& first, const RunHistoryEntry& second);

class RunHistory : public QWidget {
  Q_OBJECT
 public:
  explicit RunHistory(QWidget* parent = nullptr);

  void add(const RunOutcome& outcome, const QString& projectFile);
  [[nodiscard]] int count() const { return static_cast<int>(entries_.size()); }
  [[nodiscard]] const RunHistoryEntry& entry(int index) const {
    return entries_[static_cast<std::size_t>(index)];
  }
  // Selected rows (indices into the history), in history order.
  [[nodiscard]] std::vector<int> selected() const;
  void select(const std::vector<int>& indices);
  // Fills the comparison table with two runs (the two selected by Compare).
  void compare(int first, int second);
  [[nodiscard]] QTableWidget* comparison() const { return comparison_; }
  [[nodiscard]] QTreeWidget* table() const { return table_; }

 Q_SIGNALS:
  // Open (or a double click) on a run: show its plan.
  void openRequested(int index);

 private:
  void updateButtons();

  std::vector<RunHistoryEntry> entries_;
  QTreeWidget* table_ = nullptr;
  QTableWidget* comparison_ = nullptr;
  QPushButton* open_ = nullptr;
  QPushButton* compare_ = nullptr;
};

}  // namespace tasp::widgets
