#include "apps/report/svg_chart.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "common/xml_escape.h"

namespace t2m::apps {
namespace {

constexpr const char* kColors[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e",
                                   "#9467bd", "#8c564b", "#e377c2", "#7f7f7f"};
constexpr int kLeft = 58, kRight = 20, kTop = 26, kBottom = 40;  // px margins

std::string Number(double v) {
  char text[32];
  const double a = std::abs(v);
  // Tick labels fit the margin: 2.5M and 99.1k rather than 2.5e+06.
  if (a >= 1e6)
    std::snprintf(text, sizeof text, "%.3gM", v / 1e6);
  else if (a >= 1e4)
    std::snprintf(text, sizeof text, "%.3gk", v / 1e3);
  else if (a != 0 && a < 1e-3)
    std::snprintf(text, sizeof text, "%.2g", v);
  else
    std::snprintf(text, sizeof text, "%.4g", v);
  return text;
}

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void Add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  bool empty() const { return lo > hi; }
  void Pad() {  // a flat series still gets a visible band
    if (hi - lo < 1e-12) {
      lo -= 0.5 * (std::abs(lo) + 1e-3);
      hi += 0.5 * (std::abs(hi) + 1e-3);
    }
  }
};

}  // namespace

std::string SvgLineChart(const ChartSpec& chart) {
  Range xr, yr;
  for (const ChartSeries& s : chart.series)
    for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i)
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) {
        xr.Add(s.x[i]);
        yr.Add(s.y[i]);
      }
  const int w = chart.width, h = chart.height;
  const double pw = w - kLeft - kRight, ph = h - kTop - kBottom;
  std::string svg =
      "<svg class=\"chart\" xmlns=\"http://www.w3.org/2000/svg\" "
      "width=\"" +
      std::to_string(w) + "\" height=\"" + std::to_string(h) +
      "\" viewBox=\"0 0 " + std::to_string(w) + " " + std::to_string(h) + "\">";
  svg += "<text x=\"" + std::to_string(w / 2) +
         "\" y=\"16\" text-anchor=\"middle\" class=\"title\">" +
         common::XmlEscape(chart.title) + "</text>";
  svg += "<rect x=\"" + std::to_string(kLeft) + "\" y=\"" +
         std::to_string(kTop) + "\" width=\"" + Number(pw) + "\" height=\"" +
         Number(ph) + "\" fill=\"none\" stroke=\"#999\"/>";
  if (xr.empty()) {
    svg += "<text x=\"" + std::to_string(w / 2) + "\" y=\"" +
           std::to_string(h / 2) +
           "\" text-anchor=\"middle\">no finite values</text></svg>";
    return svg;
  }
  xr.Pad();
  yr.Pad();
  auto px = [&](double x) {
    return kLeft + (x - xr.lo) / (xr.hi - xr.lo) * pw;
  };
  auto py = [&](double y) { return kTop + (yr.hi - y) / (yr.hi - yr.lo) * ph; };
  for (int t = 0; t <= 4; ++t) {  // ticks and their labels
    const double xv = xr.lo + t * (xr.hi - xr.lo) / 4;
    const double yv = yr.lo + t * (yr.hi - yr.lo) / 4;
    svg += "<text x=\"" + Number(px(xv)) + "\" y=\"" + Number(kTop + ph + 14) +
           "\" text-anchor=\"middle\" class=\"tick\">" + Number(xv) + "</text>";
    svg += "<text x=\"" + Number(kLeft - 4) + "\" y=\"" + Number(py(yv) + 4) +
           "\" text-anchor=\"end\" class=\"tick\">" + Number(yv) + "</text>";
    svg += "<line x1=\"" + Number(kLeft) + "\" x2=\"" + Number(kLeft + pw) +
           "\" y1=\"" + Number(py(yv)) + "\" y2=\"" + Number(py(yv)) +
           "\" stroke=\"#eee\"/>";
  }
  svg += "<text x=\"" + Number(kLeft + pw / 2) + "\" y=\"" + Number(h - 6) +
         "\" text-anchor=\"middle\" class=\"axis\">" +
         common::XmlEscape(chart.x_label) + "</text>";
  svg += "<text transform=\"translate(12," + Number(kTop + ph / 2) +
         ") rotate(-90)\" text-anchor=\"middle\" class=\"axis\">" +
         common::XmlEscape(chart.y_label) + "</text>";
  int color = 0;
  for (const ChartSeries& s : chart.series) {
    std::string points;
    for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i)
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i]))
        points += Number(px(s.x[i])) + "," + Number(py(s.y[i])) + " ";
    if (points.empty()) continue;
    const char* c = kColors[color % 8];
    svg += "<polyline fill=\"none\" stroke-width=\"1.5\" stroke=\"" +
           std::string(c) + "\" points=\"" + points + "\"><title>" +
           common::XmlEscape(s.label) + "</title></polyline>";
    if (chart.series.size() > 1)
      svg += "<text x=\"" + Number(kLeft + pw - 4) + "\" y=\"" +
             Number(kTop + 12 + 12 * color) +
             "\" text-anchor=\"end\" class=\"legend\" fill=\"" + c + "\">" +
             common::XmlEscape(s.label) + "</text>";
    ++color;
  }
  return svg + "</svg>";
}

}  // namespace t2m::apps
