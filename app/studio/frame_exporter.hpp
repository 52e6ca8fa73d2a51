#pragma once
// File > Export Frames without freezing the window. Drawing a frame needs
// the GUI thread (the 3D view's OpenGL context and the widgets), so the
// exporter draws one frame per turn of the event loop; PNG encoding and
// writing, the slow part, run on a worker thread. Each frame is written to
// a temporary file and renamed into place when complete (QSaveFile), so a
// cancelled or failed export leaves only whole frames, numbered from 0
// without gaps (what ffmpeg's frame_%05d.png pattern needs). The video, when
// asked for, is made by ffmpeg as a child process after the last frame, and
// a cancel kills it and removes the unfinished video.
#include <QImage>
#include <QObject>
#include <QPointer>
#include <QString>
#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>

class QProcess;

namespace tasp::studio {

class FrameExporter : public QObject {
  Q_OBJECT
 public:
  // Draws the frame at a time of the plan (GUI thread).
  using Render = std::function<QImage(double time)>;
  struct Job {
    QString dir;  // created when missing
    double t0 = 0, t1 = 0;
    double fps = 30;  // (0, 240]
    QString video;    // "" for frames only; needs ffmpeg
  };

  explicit FrameExporter(Render render, QObject* parent = nullptr);
  ~FrameExporter() override;  // cancels and joins the writer

  // Starts an export; false (and `error`) when the job is invalid or one is
  // running. `finished` follows, also when it ends at once.
  bool start(const Job& job, QString* error);
  // Stops drawing, drops the frames not yet written and kills ffmpeg;
  // `finished` follows with cancelled = true.
  void cancel();
  [[nodiscard]] bool running() const { return running_; }
  [[nodiscard]] int total() const { return total_; }
  [[nodiscard]] int written() const;

  // The frames an export of [t0, t1] at fps writes.
  static int frameCount(double t0, double t1, double fps);
  static QString framePath(const QString& dir, int index);

 Q_SIGNALS:
  void progress(int written, int total);
  // written: whole frames on disk; error: "" unless it failed.
  void finished(int written, bool cancelled, const QString& error);

 private:
  void drawNext();
  void writerLoop();
  void onWritten(int index, bool ok);
  void finish(const QString& error);
  void startVideo();

  Render render_;
  Job job_;
  bool running_ = false;
  bool cancelled_ = false;
  int total_ = 0;
  int drawn_ = 0;
  QString error_;
  QPointer<QProcess> ffmpeg_;

  // Frames drawn and not yet written; the writer thread takes them in order.
  struct Pending {
    int index = 0;
    QImage image;
  };
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<Pending> queue_;
  bool stopWriter_ = false;
  bool dropQueued_ = false;
  int written_ = 0;
  std::thread writer_;
};

}  // namespace tasp::studio
