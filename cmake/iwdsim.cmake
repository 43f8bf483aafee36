# iwdsim_library(NAME FOLDER DEPS...): one static library per source folder; every .cpp in the
# folder belongs to it, so adding a model file needs no edit here. Position-independent, so that a
# shared module (a Python extension) can link the libraries.
function(iwdsim_library name folder)
  file(GLOB _src CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp")
  if(NOT _src)  # a folder that holds only headers so far
    add_library(${name} INTERFACE)
    target_include_directories(${name} INTERFACE "${PROJECT_SOURCE_DIR}/src")
    target_link_libraries(${name} INTERFACE ${ARGN})
    return()
  endif()
  add_library(${name} STATIC ${_src})
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_include_directories(${name} PUBLIC "${PROJECT_SOURCE_DIR}/src")
  target_link_libraries(${name} PUBLIC ${ARGN} PRIVATE iwdsim_warnings)
endfunction()

# iwdsim_test_folder(FOLDER DEPS... [TIMEOUT_OF FILTER SECONDS]): one GoogleTest executable per
# test folder. Files named *_browser.cpp drive a browser (Chromium through Node.js) and are left
# out unless IWDSIM_BROWSER_TEST is on. Each test gets a ctest timeout of 600 s; with TIMEOUT_OF,
# those the GoogleTest FILTER selects get SECONDS instead.
function(iwdsim_test_folder folder)
  cmake_parse_arguments(PARSE_ARGV 1 _opt "" "" "TIMEOUT_OF")
  file(GLOB _src CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp")
  if(NOT IWDSIM_BROWSER_TEST)
    list(FILTER _src EXCLUDE REGEX "_browser\\.cpp$")
  endif()
  if(NOT _src)
    return()
  endif()
  set(_exe test_${folder})
  add_executable(${_exe} ${_src})
  target_link_libraries(${_exe} PRIVATE ${_opt_UNPARSED_ARGUMENTS} GTest::gtest_main GTest::gmock
    iwdsim_warnings)
  target_compile_definitions(${_exe} PRIVATE IWDSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    IWDSIM_BINARY_DIR="${PROJECT_BINARY_DIR}" IWDSIM_EXE="$<TARGET_FILE:iwdsim>")
  add_dependencies(${_exe} iwdsim)
  # The report tests share one synthetic run directory and time a browser: run them one at a
  # time, with nothing else running beside them.
  set(_serial FALSE)
  if(folder STREQUAL "report")
    set(_serial TRUE)
  endif()
  set(_rest "")
  if(_opt_TIMEOUT_OF)
    list(GET _opt_TIMEOUT_OF 0 _filter)
    list(GET _opt_TIMEOUT_OF 1 _seconds)
    gtest_discover_tests(${_exe} WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}" DISCOVERY_TIMEOUT 60
      TEST_FILTER "${_filter}" PROPERTIES TIMEOUT ${_seconds} RUN_SERIAL ${_serial})
    set(_rest "-${_filter}")
  endif()
  gtest_discover_tests(${_exe} WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}" DISCOVERY_TIMEOUT 60
    TEST_FILTER "${_rest}" PROPERTIES TIMEOUT 600 RUN_SERIAL ${_serial})
endfunction()
