#pragma once
#include <QMainWindow>

namespace tasp::studio {

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(QWidget* parent = nullptr);
};

}  // namespace tasp::studio
