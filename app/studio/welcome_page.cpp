// See welcome_page.hpp.
#include "welcome_page.hpp"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QIcon>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QVBoxLayout>

namespace tasp::studio {

namespace {

constexpr int kPathRole = Qt::UserRole;
const QSize kThumbnail(240, 150);

// The first line of an example's README after its title, as its tooltip.
QString summaryOf(const QString& folder) {
  QFile f(folder + "/README.md");
  if (!f.open(QIODevice::ReadOnly)) return {};
  for (const QByteArray& raw : f.readAll().split('\n')) {
    const QString line = QString::fromUtf8(raw).trimmed();
    if (!line.isEmpty() && !line.startsWith('#')) return line;
  }
  return {};
}

}  // namespace

WelcomePage::WelcomePage(QWidget* parent) : QWidget(parent) {
  setObjectName("welcomePage");
  auto* layout = new QVBoxLayout(this);
  QFile intro(":/welcome/welcome.html");
  auto* text = new QLabel(intro.open(QIODevice::ReadOnly) ? QString::fromUtf8(intro.readAll())
                                                          : tr("<h2>TASP Studio</h2>"),
                          this);
  text->setWordWrap(true);
  text->setTextFormat(Qt::RichText);
  layout->addWidget(text);

  auto* buttons = new QHBoxLayout;
  auto* newProject = new QPushButton(tr("New Project..."), this);
  auto* open = new QPushButton(tr("Open..."), this);
  connect(newProject, &QPushButton::clicked, this, &WelcomePage::newProjectRequested);
  connect(open, &QPushButton::clicked, this, &WelcomePage::openDialogRequested);
  buttons->addWidget(newProject);
  buttons->addWidget(open);
  buttons->addStretch(1);
  layout->addLayout(buttons);

  layout->addWidget(new QLabel(tr("<b>Examples</b>"), this));
  examples_ = new QListWidget(this);
  examples_->setObjectName("welcomeExamples");
  examples_->setViewMode(QListView::IconMode);
  examples_->setIconSize(kThumbnail);
  examples_->setResizeMode(QListView::Adjust);
  examples_->setMovement(QListView::Static);
  examples_->setSpacing(8);
  examples_->setWordWrap(true);
  layout->addWidget(examples_, 3);

  layout->addWidget(new QLabel(tr("<b>Recent projects</b>"), this));
  recent_ = new QListWidget(this);
  recent_->setObjectName("welcomeRecent");
  layout->addWidget(recent_, 1);

  // A click opens it (a welcome page is browsed, not edited).
  for (QListWidget* list : {examples_, recent_})
    connect(list, &QListWidget::itemClicked, this, [this](QListWidgetItem* item) {
      Q_EMIT openRequested(item->data(kPathRole).toString());
    });
}

void WelcomePage::setExamplesFolder(const QString& folder) {
  examples_->clear();
  if (folder.isEmpty()) return;
  const QIcon fallback(":/icons/tasp-studio.svg");
  const QDir dir(folder);
  for (const QString& name : dir.entryList(QDir::Dirs | QDir::NoDotAndDotDot, QDir::Name)) {
    const QString project = dir.filePath(name + "/project.yaml");
    if (!QFileInfo::exists(project)) continue;
    const QString thumbnail = ":/welcome/thumbnails/" + name + ".png";
    auto* item = new QListWidgetItem(QFileInfo::exists(thumbnail) ? QIcon(thumbnail) : fallback,
                                     name, examples_);
    item->setData(kPathRole, project);
    item->setToolTip(summaryOf(dir.filePath(name)));
  }
}

void WelcomePage::setRecent(const QStringList& projects) {
  recent_->clear();
  for (const QString& p : projects) {
    auto* item = new QListWidgetItem(QDir::toNativeSeparators(p), recent_);
    item->setData(kPathRole, p);
  }
}

}  // namespace tasp::studio
