#pragma once
// The files of the open documents as the studio last read or wrote them,
// and a QFileSystemWatcher on each: another program changing one is noticed
// at once (changed()), and a save can ask changedOnDisk() before it would
// overwrite that program's work.
#include <QByteArray>
#include <QFileSystemWatcher>
#include <QObject>
#include <QString>
#include <map>

namespace tasp::studio {

class DiskChangeWatch : public QObject {
  Q_OBJECT
 public:
  explicit DiskChangeWatch(QObject* parent = nullptr);

  // The file as it is on disk now is the studio's own (just read or written).
  void remember(const QString& path);
  void forget(const QString& path);
  void clear();
  // The file on disk is not what the studio last read or wrote (changed, or
  // deleted). False for a file never remembered.
  [[nodiscard]] bool changedOnDisk(const QString& path) const;

 Q_SIGNALS:
  void changed(const QString& path);

 private:
  void onFileChanged(const QString& path);

  QFileSystemWatcher watcher_;
  // Path -> a digest of the contents; contents are compared, not times,
  // since a save within the file system's time resolution keeps the time.
  std::map<QString, QByteArray> known_;
  std::map<QString, bool> reported_;  // changed() once per outside change
};

}  // namespace tasp::studio
