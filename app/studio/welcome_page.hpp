#pragma once
// The welcome page, shown while no project is open: the introduction
// (resources/welcome/welcome.html), the shipped examples (each folder of the
// shipped projects holding a project.yaml, with its thumbnail from
// resources/welcome/thumbnails) and the recent projects. Activating an entry
// asks the window to open it.
#include <QStringList>
#include <QWidget>

class QListWidget;

namespace tasp::studio {

class WelcomePage : public QWidget {
  Q_OBJECT
 public:
  explicit WelcomePage(QWidget* parent = nullptr);

  // The folder whose subfolders are the examples ("" lists none).
  void setExamplesFolder(const QString& folder);
  void setRecent(const QStringList& projects);

  [[nodiscard]] QListWidget* examples() const { return examples_; }
  [[nodiscard]] QListWidget* recent() const { return recent_; }

 Q_SIGNALS:
  // A project file (or folder) to open.
  void openRequested(const QString& project);
  void newProjectRequested();
  void openDialogRequested();

 private:
  QListWidget* examples_ = nullptr;
  QListWidget* recent_ = nullptr;
};

}  // namespace tasp::studio
