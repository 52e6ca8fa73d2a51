// See frame_exporter.hpp.
#include "frame_exporter.hpp"

#include <QDir>
#include <QFile>
#include <QMetaObject>
#include <QProcess>
#include <QSaveFile>
#include <QStandardPaths>
#include <QTimer>
#include <cmath>

namespace tasp::studio {

namespace {
// Frames drawn ahead of the writer at most: bounds the memory an export
// holds (a 1920x1080 frame is 8 MB) when drawing is faster than writing.
constexpr std::size_t kMaxQueued = 4;
}  // namespace

FrameExporter::FrameExporter(Render render, QObject* parent)
    : QObject(parent), render_(std::move(render)) {}

FrameExporter::~FrameExporter() {
  {
    std::lock_guard lock(mutex_);
    stopWriter_ = true;
    dropQueued_ = true;
    queue_.clear();
  }
  wake_.notify_all();
  if (writer_.joinable()) writer_.join();
  if (ffmpeg_) {
    ffmpeg_->kill();
    ffmpeg_->waitForFinished(2000);
  }
}

int FrameExporter::frameCount(double t0, double t1, double fps) {
  return static_cast<int>(std::floor((t1 - t0) * fps + 1e-9)) + 1;
}

QString FrameExporter::framePath(const QString& dir, int index) {
  return QString("%1/frame_%2.png").arg(dir).arg(index, 5, 10, QChar('0'));
}

int FrameExporter::written() const {
  std::lock_guard lock(mutex_);
  return written_;
}

bool FrameExporter::start(const Job& job, QString* error) {
  auto fail = [&](const QString& why) {
    if (error) *error = why;
    return false;
  };
  if (running_) return fail(tr("an export is running"));
  if (!(job.fps > 0) || job.fps > 240) return fail(tr("fps must be in (0, 240]"));
  if (!(job.t1 >= job.t0)) return fail(tr("the end time is before the start time"));
  if (!QDir().mkpath(job.dir)) return fail(tr("cannot create %1").arg(job.dir));
  job_ = job;
  total_ = frameCount(job.t0, job.t1, job.fps);
  drawn_ = 0;
  written_ = 0;
  cancelled_ = false;
  error_.clear();
  stopWriter_ = false;
  dropQueued_ = false;
  running_ = true;
  writer_ = std::thread([this] { writerLoop(); });
  QTimer::singleShot(0, this, &FrameExporter::drawNext);
  return true;
}

void FrameExporter::drawNext() {
  if (!running_ || cancelled_ || drawn_ >= total_) return;
  {
    std::lock_guard lock(mutex_);
    if (queue_.size() >= kMaxQueued) {
      // The writer is behind: let the event loop run and try again shortly.
      QTimer::singleShot(5, this, &FrameExporter::drawNext);
      return;
    }
  }
  QImage image = render_(job_.t0 + drawn_ / job_.fps);
  if (image.isNull()) {
    error_ = tr("cannot draw frame %1").arg(drawn_);
    cancel();
    return;
  }
  {
    std::lock_guard lock(mutex_);
    queue_.push_back({drawn_, std::move(image)});
  }
  wake_.notify_one();
  if (++drawn_ < total_) QTimer::singleShot(0, this, &FrameExporter::drawNext);
}

void FrameExporter::writerLoop() {
  for (;;) {
    Pending frame;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return stopWriter_ || !queue_.empty(); });
      if (queue_.empty() || dropQueued_) return;
      frame = std::move(queue_.front());
      queue_.pop_front();
    }
    // Written beside its name and renamed when whole: a frame on disk is
    // never a partial PNG, whatever stops the export.
    QSaveFile file(framePath(job_.dir, frame.index));
    const bool ok =
        file.open(QIODevice::WriteOnly) && frame.image.save(&file, "PNG") && file.commit();
    {
      std::lock_guard lock(mutex_);
      if (ok) ++written_;
    }
    QMetaObject::invokeMethod(
        this, [this, index = frame.index, ok] { onWritten(index, ok); }, Qt::QueuedConnection);
  }
}

void FrameExporter::onWritten(int index, bool ok) {
  if (!running_ || cancelled_) return;
  if (!ok) {
    error_ = tr("cannot write %1").arg(framePath(job_.dir, index));
    cancel();
    return;
  }
  const int n = written();
  Q_EMIT progress(n, total_);
  if (n < total_) return;
  if (job_.video.isEmpty())
    finish({});
  else
    startVideo();
}

void FrameExporter::startVideo() {
  const QString ffmpeg = QStandardPaths::findExecutable("ffmpeg");
  if (ffmpeg.isEmpty()) {
    finish(tr("ffmpeg is not installed: frames written, no video"));
    return;
  }
  ffmpeg_ = new QProcess(this);
  connect(ffmpeg_, &QProcess::finished, this, [this](int code, QProcess::ExitStatus status) {
    const QString why = QString::fromLocal8Bit(ffmpeg_->readAllStandardError());
    ffmpeg_->deleteLater();
    if (cancelled_) {
      QFile::remove(job_.video);  // killed half-way: not a video
      finish(error_);
    } else if (status != QProcess::NormalExit || code != 0) {
      finish(tr("ffmpeg failed: %1").arg(why));
    } else {
      finish({});
    }
  });
  connect(ffmpeg_, &QProcess::errorOccurred, this, [this](QProcess::ProcessError e) {
    if (e == QProcess::FailedToStart) {
      ffmpeg_->deleteLater();
      finish(tr("ffmpeg could not start"));
    }
  });
  // Even sizes for yuv420p: crop one pixel when the frame is odd-sized.
  ffmpeg_->start(ffmpeg, {"-y", "-loglevel", "error", "-framerate", QString::number(job_.fps), "-i",
                          job_.dir + "/frame_%05d.png", "-vf", "crop=trunc(iw/2)*2:trunc(ih/2)*2",
                          "-pix_fmt", "yuv420p", job_.video});
}

void FrameExporter::cancel() {
  if (!running_ || cancelled_) return;
  cancelled_ = true;
  if (ffmpeg_) {
    ffmpeg_->kill();  // its finished handler removes the video and finishes
    return;
  }
  finish(error_);
}

void FrameExporter::finish(const QString& error) {
  if (!running_) return;
  {
    std::lock_guard lock(mutex_);
    stopWriter_ = true;
    if (cancelled_) {
      dropQueued_ = true;
      queue_.clear();
    }
  }
  wake_.notify_all();
  // At most the frame being written is waited for (it completes or its
  // temporary file is discarded; either way no partial frame remains).
  if (writer_.joinable()) writer_.join();
  running_ = false;
  const int n = written();
  Q_EMIT progress(n, total_);
  Q_EMIT finished(n, cancelled_, error);
}

}  // namespace tasp::studio
