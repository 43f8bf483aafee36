// Road fit check page: table and inline SVG figures (docs/routes.md "Fitting road statistics").
#include "report/road_fit_page.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "report/assets.hpp"
#include "report/html.hpp"

namespace iwdsim::report {

namespace {

// One figure: the generated band (filled), the measured curve (dark line) and, where given,
// the fitted target (dashed), on linear axes with a few ticks.
std::string svg_curve(const road::CheckCurve& c) {
  constexpr double W = 640, H = 300, L = 70, R = 16, T = 14, B = 44;
  double y0 = INFINITY, y1 = -INFINITY;
  for (const auto* v : {&c.measured, &c.lo, &c.hi, &c.target})
    for (double y : *v) y0 = std::min(y0, y), y1 = std::max(y1, y);
  if (!(y1 > y0)) y1 = y0 + 1.0;
  const double pad = 0.05 * (y1 - y0);
  y0 -= pad, y1 += pad;
  const double x0 = c.x_unit == "m" ? 0.0 : c.x.front(), x1 = c.x.back();
  auto X = [&](double x) { return L + (W - L - R) * (x - x0) / (x1 - x0); };
  auto Y = [&](double y) { return T + (H - T - B) * (y1 - y) / (y1 - y0); };
  std::string s = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{}\" height=\"{}\" "
      "font-family=\"DejaVu Sans, Arial\" font-size=\"11\">",
      W, H);
  s += fmt::format(
      "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" "
      "stroke=\"#999\"/>",
      L, T, W - L - R, H - T - B);
  for (int i = 0; i <= 4; ++i) {
    const double y = y0 + (y1 - y0) * i / 4, x = x0 + (x1 - x0) * i / 4;
    s += fmt::format(
        "<line x1=\"{0}\" x2=\"{1}\" y1=\"{2:.1f}\" y2=\"{2:.1f}\" stroke=\"#eee\"/>"
        "<text x=\"{3}\" y=\"{4:.1f}\" text-anchor=\"end\">{5:.3g}</text>",
        L, W - R, Y(y), L - 4, Y(y) + 4, y);
    s += fmt::format("<text x=\"{:.1f}\" y=\"{}\" text-anchor=\"middle\">{:.3g}</text>", X(x),
                     H - B + 16, x);
  }
  s += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">{} [{}]</text>",
                   L + (W - L - R) / 2, H - 8, c.x_unit == "m" ? "lag" : "probability",
                   c.x_unit == "m" ? "m" : "-");
  std::string band = "<polygon fill=\"#9ec5e8\" fill-opacity=\"0.6\" stroke=\"none\" points=\"";
  for (std::size_t i = 0; i < c.x.size(); ++i)
    band += fmt::format("{:.1f},{:.1f} ", X(c.x[i]), Y(c.hi[i]));
  for (std::size_t i = c.x.size(); i-- > 0;)
    band += fmt::format("{:.1f},{:.1f} ", X(c.x[i]), Y(c.lo[i]));
  s += band + "\"/>";
  auto line = [&](const std::vector<double>& v, const char* style) {
    std::string p = fmt::format("<polyline fill=\"none\" {} points=\"", style);
    for (std::size_t i = 0; i < v.size(); ++i)
      p += fmt::format("{:.1f},{:.1f} ", X(c.x[i]), Y(v[i]));
    return p + "\"/>";
  };
  if (!c.target.empty()) s += line(c.target, "stroke=\"#c0392b\" stroke-dasharray=\"5,4\"");
  s += line(c.measured, "stroke=\"#222\" stroke-width=\"2\"");
  return s + "</svg>";
}

}  // namespace

std::string road_fit_page(const road::FitCheck& check, const road::RoadFit& fit,
                          const std::string& title, const std::string& road_file) {
  std::string s = html::head(title);
  s += std::string(assets::report_css());
  s += "</style></head><body>\n<header><h1>" + html::esc(title) + "</h1><p>" +
       fmt::format(
           "{} routes of {:g} m generated from {} (seeds 1…{}) against {:g} m of measured "
           "road; {} of {} statistics inside the 2.5–97.5 % band",
           check.routes, check.length_m, html::esc(road_file), check.routes, fit.length_m,
           check.inside(), check.rows.size()) +
       "</p></header>\n<main>\n";
  s += "<section class=\"figure\"><h2>Statistics: measured and generated</h2><table>"
       "<tr><th>function</th><th>statistic</th><th>unit</th><th>measured</th><th>2.5 %</th>"
       "<th>median</th><th>97.5 %</th><th>inside</th></tr>\n";
  for (const auto& r : check.rows)
    s += fmt::format(
        "<tr><td class=\"text\">{}</td><td class=\"text\">{}</td><td>{}</td><td>{:.4g}</td>"
        "<td>{:.4g}</td><td>{:.4g}</td><td>{:.4g}</td><td>{}</td></tr>\n",
        r.function, html::esc(r.statistic), r.unit, r.measured, r.lo, r.median, r.hi,
        r.inside() ? "yes" : "<b>no</b>");
  s += "</table><p class=\"note\">Band: the 2.5 and 97.5 % quantiles of the statistic over the "
       "generated routes, each as long as the measured roads together.</p></section>\n";
  for (const auto& c : check.curves) {
    s += "<section class=\"figure\"><h2>" + html::esc(c.function + ": " + c.what) + "</h2>";
    s += svg_curve(c);
    s += "<p class=\"note\">Black: measured; blue band: 2.5–97.5 % of the generated routes";
    s += c.target.empty() ? "" : "; red dashed: the fitted correlation function (with cut-off)";
    s += ".</p></section>\n";
  }
  return s + "</main></body></html>\n";
}

}  // namespace iwdsim::report
