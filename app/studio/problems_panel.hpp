#pragma once
// The Problems panel: the open project's diagnostics (the loader's, the
// editors' live ones, the verifier's on the last plan), one row each, the
// message first and then where it is, relative to the project folder (a file
// outside it keeps its absolute path). Activating a row asks to jump there.
#include <QStringList>
#include <QTreeWidget>

namespace tasp::studio {

class ProblemsPanel : public QTreeWidget {
  Q_OBJECT
 public:
  explicit ProblemsPanel(QWidget* parent = nullptr);

  // The folder paths are shown relative to ("" shows them absolute).
  void setProjectFolder(const QString& folder) { folder_ = folder; }
  void clearEntries() { clear(); }
  // `file` absolute, or a name that is no file ("plan"); line 0: no place.
  void add(const QString& severity, const QString& file, int line, int col, const QString& message);
  // The rows as "where: severity: message", where as shown.
  [[nodiscard]] QStringList lines() const;
  // How `file` (absolute) at line:col is shown.
  [[nodiscard]] QString where(const QString& file, int line, int col) const;

 Q_SIGNALS:
  void jumpRequested(const QString& file, int line, int col);

 private:
  QString folder_;
};

}  // namespace tasp::studio
