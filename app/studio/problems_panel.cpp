// See problems_panel.hpp.
#include "problems_panel.hpp"

#include <QDir>
#include <QFileInfo>
#include <QHeaderView>

namespace tasp::studio {

namespace {
enum Column { kMessage, kWhere, kSeverity };
enum Role { kFileRole = Qt::UserRole, kLineRole, kColRole };
}  // namespace

ProblemsPanel::ProblemsPanel(QWidget* parent) : QTreeWidget(parent) {
  setHeaderLabels({tr("Message"), tr("Where"), tr("Severity")});
  setRootIsDecorated(false);
  // The message takes the width; where and severity what they need.
  header()->setStretchLastSection(false);
  header()->setSectionResizeMode(kMessage, QHeaderView::Stretch);
  header()->setSectionResizeMode(kWhere, QHeaderView::ResizeToContents);
  header()->setSectionResizeMode(kSeverity, QHeaderView::ResizeToContents);
  connect(this, &QTreeWidget::itemActivated, this, [this](QTreeWidgetItem* item) {
    Q_EMIT jumpRequested(item->data(0, kFileRole).toString(), item->data(0, kLineRole).toInt(),
                         item->data(0, kColRole).toInt());
  });
}

QString ProblemsPanel::where(const QString& file, int line, int col) const {
  QString shown = file;
  if (!folder_.isEmpty() && QFileInfo(file).isAbsolute()) {
    const QString rel = QDir(folder_).relativeFilePath(file);
    if (!rel.startsWith("../")) shown = rel;  // outside the project: absolute
  }
  if (line > 0) shown += QString(":%1:%2").arg(line).arg(col);
  return shown;
}

void ProblemsPanel::add(const QString& severity, const QString& file, int line, int col,
                        const QString& message) {
  auto* i = new QTreeWidgetItem(this, {message, where(file, line, col), severity});
  i->setData(0, kFileRole, file);
  i->setData(0, kLineRole, line);
  i->setData(0, kColRole, col);
  i->setToolTip(kMessage, message);
  i->setToolTip(kWhere, line > 0 ? QString("%1:%2:%3").arg(file).arg(line).arg(col) : file);
  i->setForeground(kSeverity, severity == "error"  ? QColor(210, 60, 60)
                              : severity == "note" ? QColor(90, 150, 90)
                                                   : QColor(200, 150, 30));
}

QStringList ProblemsPanel::lines() const {
  QStringList out;
  for (int i = 0; i < topLevelItemCount(); ++i) {
    const auto* it = topLevelItem(i);
    out << it->text(kWhere) + ": " + it->text(kSeverity) + ": " + it->text(kMessage);
  }
  return out;
}

}  // namespace tasp::studio
