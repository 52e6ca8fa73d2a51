#pragma once
// Panels that explain a plan in words: the symbolic state at the current
// step with what the action changed (StateInspector), and every task plan
// tried with every refinement attempt (RefinementTree).
#include <QTreeWidget>
#include <memory>

namespace tasp::tamp {
struct RefinedPlan;
struct RefinementLog;
}  // namespace tasp::tamp

namespace tasp::widgets {

// The state before the current action, and its effects: added facts ("+",
// green), deleted facts ("-", red), then the facts that stay, and the world
// changes the refinement made (joints, attachments).
class StateInspector : public QTreeWidget {
  Q_OBJECT
 public:
  explicit StateInspector(QWidget* parent = nullptr);
  void setPlan(std::shared_ptr<const tamp::RefinedPlan> plan);
  void setAction(int action);
  // For tests: the lines under a section ("added", "deleted", "unchanged", "world").
  [[nodiscard]] QStringList section(const QString& name) const;

 private:
  std::shared_ptr<const tamp::RefinedPlan> plan_;
  int action_ = -2;
};

// Task plans (top level: index, pass, where it was planned from, outcome,
// the facts learned just before it) and under each its refinement attempts
// (step, action, skill, sample, the failing check, the message). Failures
// are red, explanation re-runs italic, learned facts bold.
class RefinementTree : public QTreeWidget {
  Q_OBJECT
 public:
  explicit RefinementTree(QWidget* parent = nullptr);
  void setLog(std::shared_ptr<const tamp::RefinementLog> log);
  [[nodiscard]] const std::shared_ptr<const tamp::RefinementLog>& log() const { return log_; }
  // Selects the first failed attempt (not an explanation re-run); false if none.
  bool selectFirstFailure();

 Q_SIGNALS:
  // An attempt was selected: its index in log()->attempts.
  void attemptSelected(int attempt);

 private:
  std::shared_ptr<const tamp::RefinementLog> log_;
};

}  // namespace tasp::widgets
