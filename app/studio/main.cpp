// tasp-studio: see main_window.hpp.
#include <QApplication>

#include "main_window.hpp"

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  tasp::studio::MainWindow w;
  w.show();
  return QApplication::exec();
}
