add_custom_target(iwdsim_benches)  # every benchmark: make test builds them in Release
file(GLOB _bench CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
foreach(src ${_bench})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  add_dependencies(iwdsim_benches ${name})
  target_link_libraries(${name} PRIVATE iwdsim_cli iwdsim_report iwdsim_io iwdsim_analysis
    iwdsim_driver iwdsim_road iwdsim_core benchmark::benchmark iwdsim_warnings)
  target_compile_definitions(${name} PRIVATE IWDSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
# The report benchmark builds the 100 km synthetic run of the report tests.
target_sources(bench_report PRIVATE "${PROJECT_SOURCE_DIR}/tests/report/synthetic_run.cpp")
target_include_directories(bench_report PRIVATE "${PROJECT_SOURCE_DIR}/tests/report")
