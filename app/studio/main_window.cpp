#include "main_window.hpp"

namespace tasp::studio {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {}

}  // namespace tasp::studio
