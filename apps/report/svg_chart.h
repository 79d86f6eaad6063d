// A line chart as inline SVG (no script, no external file): the report's
// curves stay viewable offline and in any browser.
#ifndef T2M_APPS_REPORT_SVG_CHART_H_
#define T2M_APPS_REPORT_SVG_CHART_H_

#include <string>
#include <vector>

namespace t2m::apps {

struct ChartSeries {
  std::string label;
  std::vector<double> x, y;  // same length; NaN points are skipped
};

struct ChartSpec {
  std::string title, x_label, y_label;
  std::vector<ChartSeries> series;
  int width = 460, height = 260;  // px
};

// <svg class="chart" ...> with axes, 5 ticks a side, one polyline per
// series with at least one finite point, and a legend. A chart with no
// finite point says so in its plot area.
std::string SvgLineChart(const ChartSpec& chart);

}  // namespace t2m::apps

#endif  // T2M_APPS_REPORT_SVG_CHART_H_
