#include "predgait/io/svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "predgait/core/text_numbers.hpp"

namespace predgait::svg {

namespace {

const char* kPalette[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd",
                          "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};

std::string escape(const std::string& s) { return text::markupEscaped(s); }

// A white canvas of width x height (six significant digits from here on).
void beginSvg(std::ostringstream& os, double width, double height) {
  os << std::setprecision(6);
  os << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
     << "\" font-family=\"sans-serif\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
}

// A bold title centred at x, 20 px from the top.
void svgTitle(std::ostringstream& os, double x, int fontSize, const std::string& title) {
  os << "<text x=\"" << x << "\" y=\"20\" text-anchor=\"middle\" font-size=\"" << fontSize
     << "\" font-weight=\"bold\">" << escape(title) << "</text>\n";
}

std::string number(double v) {
  std::ostringstream ss;
  ss << std::setprecision(4) << v;
  return ss.str();
}

// "Nice" tick spacing: 1, 2 or 5 times a power of ten, about `count` ticks.
double tickStep(double range, int count) {
  if (!(range > 0.0)) return 1.0;
  const double raw = range / count;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / p;
  return (f < 1.5 ? 1.0 : f < 3.5 ? 2.0 : f < 7.5 ? 5.0 : 10.0) * p;
}

void range(const LinePlot& plot, double& x0, double& x1, double& y0, double& y1) {
  x0 = y0 = std::numeric_limits<double>::infinity();
  x1 = y1 = -std::numeric_limits<double>::infinity();
  for (const LineSeries& s : plot.series)
    for (Eigen::Index i = 0; i < std::min(s.x.size(), s.y.size()); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      x0 = std::min(x0, s.x[i]);
      x1 = std::max(x1, s.x[i]);
      y0 = std::min(y0, s.y[i]);
      y1 = std::max(y1, s.y[i]);
    }
  if (!(x0 <= x1)) x0 = 0.0, x1 = 1.0;
  if (!(y0 <= y1)) y0 = 0.0, y1 = 1.0;
  if (y1 - y0 < 1e-12 * std::max(1.0, std::abs(y0))) y0 -= 0.5, y1 += 0.5;
  const double pad = 0.05 * (y1 - y0);
  y0 -= pad;
  y1 += pad;
}

void panel(std::ostringstream& os, const LinePlot& plot, double ox, double oy, double w, double h) {
  const double left = 62, right = 12, top = 26, bottom = 42;
  const double pw = w - left - right, ph = h - top - bottom;
  double x0, x1, y0, y1;
  range(plot, x0, x1, y0, y1);
  auto X = [&](double x) { return ox + left + (x - x0) / (x1 - x0) * pw; };
  auto Y = [&](double y) { return oy + top + (1.0 - (y - y0) / (y1 - y0)) * ph; };
  os << "<text x=\"" << ox + left + pw / 2 << "\" y=\"" << oy + 17
     << "\" text-anchor=\"middle\" font-size=\"13\" font-weight=\"bold\">" << escape(plot.title) << "</text>\n";
  os << "<rect x=\"" << ox + left << "\" y=\"" << oy + top << "\" width=\"" << pw << "\" height=\"" << ph
     << "\" fill=\"none\" stroke=\"#444\"/>\n";
  const double xs = tickStep(x1 - x0, 6), ys = tickStep(y1 - y0, 5);
  for (double t = std::ceil(x0 / xs) * xs; t <= x1 + 1e-9 * xs; t += xs) {
    os << "<line x1=\"" << X(t) << "\" y1=\"" << oy + top << "\" x2=\"" << X(t) << "\" y2=\"" << oy + top + ph
       << "\" stroke=\"#ddd\"/>\n<text x=\"" << X(t) << "\" y=\"" << oy + top + ph + 14
       << "\" text-anchor=\"middle\" font-size=\"10\">" << number(t) << "</text>\n";
  }
  for (double t = std::ceil(y0 / ys) * ys; t <= y1 + 1e-9 * ys; t += ys) {
    os << "<line x1=\"" << ox + left << "\" y1=\"" << Y(t) << "\" x2=\"" << ox + left + pw << "\" y2=\"" << Y(t)
       << "\" stroke=\"#ddd\"/>\n<text x=\"" << ox + left - 4 << "\" y=\"" << Y(t) + 3
       << "\" text-anchor=\"end\" font-size=\"10\">" << number(std::abs(t) < 1e-12 * ys ? 0.0 : t) << "</text>\n";
  }
  os << "<text x=\"" << ox + left + pw / 2 << "\" y=\"" << oy + h - 8 << "\" text-anchor=\"middle\" font-size=\"11\">"
     << escape(plot.xLabel) << "</text>\n";
  os << "<text transform=\"translate(" << ox + 14 << "," << oy + top + ph / 2
     << ") rotate(-90)\" text-anchor=\"middle\" font-size=\"11\">" << escape(plot.yLabel) << "</text>\n";
  for (size_t k = 0; k < plot.series.size(); ++k) {
    const LineSeries& s = plot.series[k];
    const std::string color = s.color.empty() ? kPalette[k % 10] : s.color;
    os << "<polyline fill=\"none\" stroke=\"" << color << "\" stroke-width=\"1.6\""
       << (s.dashed ? " stroke-dasharray=\"5,3\"" : "") << " points=\"";
    for (Eigen::Index i = 0; i < std::min(s.x.size(), s.y.size()); ++i)
      if (std::isfinite(s.y[i])) os << X(s.x[i]) << "," << Y(s.y[i]) << " ";
    os << "\"/>\n";
    if (plot.legend && !s.label.empty()) {
      const double ly = oy + top + 12 + 13 * k;
      os << "<line x1=\"" << ox + left + pw - 110 << "\" y1=\"" << ly - 4 << "\" x2=\"" << ox + left + pw - 92
         << "\" y2=\"" << ly - 4 << "\" stroke=\"" << color << "\" stroke-width=\"2\""
         << (s.dashed ? " stroke-dasharray=\"5,3\"" : "") << "/>\n<text x=\"" << ox + left + pw - 88 << "\" y=\""
         << ly << "\" font-size=\"10\">" << escape(s.label) << "</text>\n";
    }
  }
}

}  // namespace

std::string renderLinePlots(const std::vector<LinePlot>& panels, int columns, int panelWidth, int panelHeight,
                            const std::string& title) {
  columns = std::max(1, columns);
  const int rows = static_cast<int>((panels.size() + columns - 1) / columns);
  const int head = title.empty() ? 0 : 30;
  const int width = columns * panelWidth, height = rows * panelHeight + head;
  std::ostringstream os;
  beginSvg(os, width, height);
  if (!title.empty()) svgTitle(os, width / 2, 15, title);
  for (size_t i = 0; i < panels.size(); ++i)
    panel(os, panels[i], (i % columns) * panelWidth, head + (i / columns) * panelHeight, panelWidth, panelHeight);
  os << "</svg>\n";
  return os.str();
}

std::string renderHeatMap(const HeatMap& map, int width) {
  const double left = 110, right = 70, top = 34, rowHeight = 14;
  const double bottom = map.columnLabels.empty() ? 42 : 110;
  const Eigen::Index nr = map.values.rows(), ncols = map.values.cols();
  const double height = top + bottom + rowHeight * nr;
  const double pw = width - left - right;
  std::ostringstream os;
  beginSvg(os, width, height);
  svgTitle(os, left + pw / 2, 14, map.title);
  const double span = map.maxValue - map.minValue > 0 ? map.maxValue - map.minValue : 1.0;
  auto color = [&](double v) {
    const double t = std::clamp((v - map.minValue) / span, 0.0, 1.0);
    int r = static_cast<int>(255 - 100 * t), g = static_cast<int>(255 - 245 * t), b = static_cast<int>(255 - 245 * t);
    if (map.diverging) {
      // Dark blue (min) through white (the middle) to dark red (max).
      const double u = std::abs(2.0 * t - 1.0);
      const int fade = static_cast<int>(255 - 245 * u), deep = static_cast<int>(255 - 100 * u);
      r = t >= 0.5 ? deep : fade;
      g = fade;
      b = t >= 0.5 ? fade : deep;
    }
    std::ostringstream c;
    c << "rgb(" << r << "," << g << "," << b << ")";
    return c.str();
  };
  const double cw = ncols > 0 ? pw / ncols : pw;
  for (Eigen::Index i = 0; i < nr; ++i) {
    const double y = top + rowHeight * i;
    if (i < static_cast<Eigen::Index>(map.rowLabels.size()))
      os << "<text x=\"" << left - 4 << "\" y=\"" << y + rowHeight - 3 << "\" text-anchor=\"end\" font-size=\"10\">"
         << escape(map.rowLabels[i]) << "</text>\n";
    for (Eigen::Index j = 0; j < ncols; ++j)
      os << "<rect x=\"" << left + cw * j << "\" y=\"" << y << "\" width=\"" << cw + 0.5 << "\" height=\""
         << rowHeight << "\" fill=\"" << color(map.values(i, j)) << "\"/>\n";
  }
  os << "<rect x=\"" << left << "\" y=\"" << top << "\" width=\"" << pw << "\" height=\"" << rowHeight * nr
     << "\" fill=\"none\" stroke=\"#444\"/>\n";
  if (!map.columnLabels.empty()) {
    for (size_t j = 0; j < map.columnLabels.size() && static_cast<Eigen::Index>(j) < ncols; ++j) {
      const double x = left + cw * (j + 0.5), y = top + rowHeight * nr + 8;
      os << "<text x=\"" << x << "\" y=\"" << y << "\" transform=\"rotate(40 " << x << " " << y
         << ")\" font-size=\"9\">" << escape(map.columnLabels[j]) << "</text>\n";
    }
  } else if (map.x.size() > 1) {
    const double x0 = map.x[0], x1 = map.x[map.x.size() - 1], step = tickStep(x1 - x0, 5);
    for (double t = std::ceil(x0 / step) * step; t <= x1 + 1e-9; t += step)
      os << "<text x=\"" << left + (t - x0) / (x1 - x0) * pw << "\" y=\"" << top + rowHeight * nr + 14
         << "\" text-anchor=\"middle\" font-size=\"10\">" << number(t) << "</text>\n";
  }
  os << "<text x=\"" << left + pw / 2 << "\" y=\"" << height - 8 << "\" text-anchor=\"middle\" font-size=\"11\">"
     << escape(map.xLabel) << "</text>\n";
  // Colour bar.
  for (int k = 0; k < 20; ++k) {
    const double v = map.minValue + span * (19 - k) / 19.0;
    os << "<rect x=\"" << width - right + 14 << "\" y=\"" << top + k * 8 << "\" width=\"14\" height=\"8\" fill=\""
       << color(v) << "\"/>\n";
  }
  os << "<text x=\"" << width - right + 32 << "\" y=\"" << top + 8 << "\" font-size=\"10\">" << number(map.maxValue)
     << "</text>\n<text x=\"" << width - right + 32 << "\" y=\"" << top + 160 << "\" font-size=\"10\">"
     << number(map.minValue) << "</text>\n";
  os << "</svg>\n";
  return os.str();
}

std::string renderBarChart(const BarChart& chart, int width, int height) {
  const double left = 70, right = 20, top = 34, bottom = 90;
  const double pw = width - left - right, ph = height - top - bottom;
  const Eigen::Index nc = chart.values.rows(), ns = chart.values.cols();
  double lo = 0.0, hi = 0.0;
  if (chart.values.size() > 0) {
    lo = std::min(0.0, chart.values.minCoeff());
    hi = std::max(0.0, chart.values.maxCoeff());
  }
  if (!(hi > lo)) hi = lo + 1.0;
  const double pad = 0.05 * (hi - lo);
  if (lo < 0.0) lo -= pad;
  hi += pad;
  auto yOf = [&](double v) { return top + (hi - v) / (hi - lo) * ph; };
  std::ostringstream os;
  beginSvg(os, width, height);
  svgTitle(os, left + pw / 2, 14, chart.title);
  const double step = tickStep(hi - lo, 5);
  for (double t = std::ceil(lo / step) * step; t <= hi + 1e-12; t += step) {
    os << "<line x1=\"" << left << "\" x2=\"" << left + pw << "\" y1=\"" << yOf(t) << "\" y2=\"" << yOf(t)
       << "\" stroke=\"#ddd\"/>\n<text x=\"" << left - 4 << "\" y=\"" << yOf(t) + 3
       << "\" text-anchor=\"end\" font-size=\"10\">" << number(std::abs(t) < 1e-12 * step ? 0.0 : t) << "</text>\n";
  }
  const double gw = nc > 0 ? pw / nc : pw, bw = ns > 0 ? 0.8 * gw / ns : 0.0;
  for (Eigen::Index c = 0; c < nc; ++c) {
    for (Eigen::Index k = 0; k < ns; ++k) {
      const double v = chart.values(c, k), y0 = yOf(std::max(v, 0.0)), y1 = yOf(std::min(v, 0.0));
      os << "<rect x=\"" << left + gw * c + 0.1 * gw + bw * k << "\" y=\"" << y0 << "\" width=\"" << bw
         << "\" height=\"" << y1 - y0 << "\" fill=\"" << kPalette[k % 10] << "\"/>\n";
    }
    if (c < static_cast<Eigen::Index>(chart.categories.size())) {
      const double x = left + gw * (c + 0.5), y = top + ph + 12;
      os << "<text x=\"" << x << "\" y=\"" << y << "\" transform=\"rotate(30 " << x << " " << y
         << ")\" font-size=\"10\">" << escape(chart.categories[c]) << "</text>\n";
    }
  }
  os << "<line x1=\"" << left << "\" x2=\"" << left + pw << "\" y1=\"" << yOf(0.0) << "\" y2=\"" << yOf(0.0)
     << "\" stroke=\"#444\"/>\n";
  os << "<text x=\"14\" y=\"" << top + ph / 2 << "\" transform=\"rotate(-90 14 " << top + ph / 2
     << ")\" text-anchor=\"middle\" font-size=\"11\">" << escape(chart.yLabel) << "</text>\n";
  for (size_t k = 0; k < chart.seriesLabels.size(); ++k)
    os << "<rect x=\"" << left + 8 + 130 * (k % 5) << "\" y=\"" << height - 22 - 14 * (k / 5)
       << "\" width=\"10\" height=\"10\" fill=\"" << kPalette[k % 10] << "\"/>\n<text x=\""
       << left + 22 + 130 * (k % 5) << "\" y=\"" << height - 13 - 14 * (k / 5) << "\" font-size=\"10\">"
       << escape(chart.seriesLabels[k]) << "</text>\n";
  os << "</svg>\n";
  return os.str();
}

}  // namespace predgait::svg
