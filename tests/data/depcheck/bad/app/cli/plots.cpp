// Fixture: the headless CLI including Qt, and a report_plots header that
// shows Qt types (only report_plots.hpp is allowed there).
#include <QImage>

#include "tasp/report_plots/report_charts.hpp"
#include "tasp/report_plots/report_plots.hpp"
