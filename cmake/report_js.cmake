# Front-end assets of report.html (docs/report.md §3) and of the campaign's report.html (docs/
# report.md, "The campaign report"): echarts from npm (scripts/report-js/package-lock.json) is
# installed into the build tree by scripts/npm-install.sh and, with the reports' own JS and CSS,
# compiled into iwdsim_report as string constants, so each report is one offline file and iwdsim
# runs from the build tree without data files.
# playwright-core (browser test) comes with it.
set(IWDSIM_JS_DIR "${PROJECT_BINARY_DIR}/report-js" CACHE INTERNAL "")
set(_echarts "${IWDSIM_JS_DIR}/node_modules/echarts/dist/echarts.min.js")
set(_lock "${PROJECT_SOURCE_DIR}/scripts/report-js/package-lock.json")
add_custom_command(OUTPUT "${_echarts}"
  COMMAND bash "${PROJECT_SOURCE_DIR}/scripts/npm-install.sh" "${IWDSIM_JS_DIR}"
  DEPENDS "${_lock}" "${PROJECT_SOURCE_DIR}/scripts/report-js/package.json"
          "${PROJECT_SOURCE_DIR}/scripts/npm-install.sh"
  COMMENT "npm ci: report front-end packages" VERBATIM)
set(_gen "${PROJECT_BINARY_DIR}/generated/report_assets.cpp")
set(_app_js "${PROJECT_SOURCE_DIR}/src/report/report.js")
set(_app_css "${PROJECT_SOURCE_DIR}/src/report/report.css")
set(_campaign_js "${PROJECT_SOURCE_DIR}/src/report/campaign_report.js")
set(_verdict_js "${PROJECT_SOURCE_DIR}/src/report/report_verdict.js")
add_custom_command(OUTPUT "${_gen}"
  COMMAND ${CMAKE_COMMAND} -E make_directory "${PROJECT_BINARY_DIR}/generated"
  COMMAND node "${PROJECT_SOURCE_DIR}/scripts/embed-assets.cjs" "${_gen}"
          "echarts_js=${_echarts}" "report_js=${_app_js}" "report_css=${_app_css}"
          "campaign_report_js=${_campaign_js}" "report_verdict_js=${_verdict_js}"
  DEPENDS "${_echarts}" "${_app_js}" "${_app_css}" "${_campaign_js}" "${_verdict_js}"
          "${PROJECT_SOURCE_DIR}/scripts/embed-assets.cjs"
  COMMENT "Embedding report assets" VERBATIM)
target_sources(iwdsim_report PRIVATE "${_gen}")
