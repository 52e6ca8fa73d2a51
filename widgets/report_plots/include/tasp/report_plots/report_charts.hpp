#pragma once
// The batch report's three charts (issue 19), built from a batch's run
// records: the time distribution per task and setting (box plots), the
// share of runs solved within a time limit (one line per setting), and time
// against plan length (one scatter per setting). A setting combination has
// the same colour in all three. The studio's Batch panel shows them in a
// QChartView; `tasp batch report` renders them (chart_image.hpp). Callers
// that hold or show the chart include <QChart> themselves.
#include <QtCharts/qchartglobal.h>

#include <memory>
#include <vector>

#include "tasp/batch/run_record.hpp"

QT_BEGIN_NAMESPACE
class QChart;
QT_END_NAMESPACE

namespace tasp::report_plots {

// Box plots of the solved runs' times (min, quartiles, median, max; the
// quartiles as in the report's table), one box per task and setting, the
// tasks along the x axis.
std::unique_ptr<QChart> makeTimeDistributionChart(const std::vector<batch::RunRecord>& records);
// For each time limit t from 0 to the longest solved run: the percentage of
// a setting's runs (every status) solved within t.
std::unique_ptr<QChart> makeSuccessRateChart(const std::vector<batch::RunRecord>& records);
// Each solved run with a known plan length: length (actions) against time.
std::unique_ptr<QChart> makeTimeAgainstLengthChart(const std::vector<batch::RunRecord>& records);

}  // namespace tasp::report_plots
