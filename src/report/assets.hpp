// Front-end files compiled into the executable by cmake/report_js.cmake (docs/report.md §3):
// echarts from npm (scripts/report-js), the run report's own JS and CSS, and the campaign
// report's JS (it shares the CSS).
#pragma once

#include <string_view>

namespace iwdsim::report::assets {

std::string_view echarts_js();          ///< echarts/dist/echarts.min.js
std::string_view report_js();           ///< src/report/report.js
std::string_view report_css();          ///< src/report/report.css
std::string_view campaign_report_js();  ///< src/report/campaign_report.js
std::string_view report_verdict_js();   ///< src/report/report_verdict.js (runs with a verdict)

}  // namespace iwdsim::report::assets
