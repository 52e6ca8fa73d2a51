#include "disk_change_watch.hpp"

#include <QCryptographicHash>
#include <QFile>

namespace tasp::studio {

namespace {

// A digest of the file's contents; empty when it cannot be read.
QByteArray digestOf(const QString& path) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) return {};
  QCryptographicHash h(QCryptographicHash::Sha256);
  h.addData(&f);
  return h.result();
}

}  // namespace

DiskChangeWatch::DiskChangeWatch(QObject* parent) : QObject(parent) {
  connect(&watcher_, &QFileSystemWatcher::fileChanged, this, &DiskChangeWatch::onFileChanged);
}

void DiskChangeWatch::remember(const QString& path) {
  known_[path] = digestOf(path);
  reported_[path] = false;
  if (!watcher_.files().contains(path)) watcher_.addPath(path);
}

void DiskChangeWatch::forget(const QString& path) {
  known_.erase(path);
  reported_.erase(path);
  watcher_.removePath(path);
}

void DiskChangeWatch::clear() {
  known_.clear();
  reported_.clear();
  if (!watcher_.files().isEmpty()) watcher_.removePaths(watcher_.files());
}

bool DiskChangeWatch::changedOnDisk(const QString& path) const {
  const auto it = known_.find(path);
  return it != known_.end() && digestOf(path) != it->second;
}

void DiskChangeWatch::onFileChanged(const QString& path) {
  // Programs that save by writing a new file and renaming it over the old
  // one end the watch on it: watch the path again.
  if (!watcher_.files().contains(path) && QFile::exists(path)) watcher_.addPath(path);
  if (!changedOnDisk(path) || reported_[path]) return;
  reported_[path] = true;
  Q_EMIT changed(path);
}

}  // namespace tasp::studio
