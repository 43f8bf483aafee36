// Front-end files compiled into the executable by cmake/report_js.cmake (docs/report.md §3):
// echarts from npm (scripts/report-js) and the report's own JS and CSS.
#pragma once

#include <string_view>

namespace iwdsim::report::assets {

std::string_view echarts_js();  ///< echarts/dist/echarts.min.js
std::string_view report_js();   ///< src/report/report.js
std::string_view report_css();  ///< src/report/report.css

}  // namespace iwdsim::report::assets
