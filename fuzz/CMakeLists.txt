# Fuzz targets of the YAML and CSV loaders (docs/fuzzing.md), built with IWDSIM_FUZZ (the `fuzz`
# preset: clang, libFuzzer). Every library is compiled with -fsanitize=fuzzer-no-link,address,
# undefined (CMakeLists.txt); the targets link libFuzzer's main (-fsanitize=fuzzer).

# The input maps' reader without the rest of src/input (input_map.cpp and controls.cpp need no
# SDL, so the fuzz build needs no window libraries).
add_library(iwdsim_fuzz_input_map STATIC "${PROJECT_SOURCE_DIR}/src/input/input_map.cpp"
  "${PROJECT_SOURCE_DIR}/src/input/controls.cpp")
target_include_directories(iwdsim_fuzz_input_map PUBLIC "${PROJECT_SOURCE_DIR}/src")
target_link_libraries(iwdsim_fuzz_input_map PUBLIC iwdsim_io iwdsim_core fmt::fmt
  PRIVATE iwdsim_warnings)

set(IWDSIM_FUZZ_SECONDS 60 CACHE STRING "Seconds of each fuzz target's ctest run")

# The loaders of files people write (yaml, csv), and of the files iwdsim writes and reads back
# (state: campaign-state.json, record: rows/NNNNNNN.json, manifest: manifest.json, summary:
# summary.json, read by the report), and the OpenDRIVE reader (xodr).
set(_libs_yaml iwdsim_io iwdsim_fuzz_input_map)
set(_libs_csv iwdsim_io iwdsim_fuzz_input_map)
set(_libs_state iwdsim_campaign)
set(_libs_record iwdsim_campaign)
set(_libs_manifest iwdsim_campaign)
set(_libs_summary iwdsim_report)
set(_libs_xodr iwdsim_io)
set(_libs_gpx iwdsim_io)  # GPS tracks (GPX text), projected and smoothed
set(_kinds yaml csv state record manifest summary xodr gpx)
foreach(kind ${_kinds})
  add_executable(fuzz_${kind} fuzz_${kind}.cpp)
  target_link_libraries(fuzz_${kind} PRIVATE ${_libs_${kind}} iwdsim_warnings)
  target_link_options(fuzz_${kind} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(fuzz_${kind} PRIVATE IWDSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()

# One short run of each target (make test): new inputs into the build tree, seeds read from the
# repository; two at a time on two cores (ctest -j 2), each on a core of its own.
set(_yaml_seeds "${CMAKE_CURRENT_SOURCE_DIR}/corpus/yaml" "${PROJECT_SOURCE_DIR}/vehicles"
  "${PROJECT_SOURCE_DIR}/roads" "${PROJECT_SOURCE_DIR}/scenarios" "${PROJECT_SOURCE_DIR}/inputs")
set(_csv_seeds "${CMAKE_CURRENT_SOURCE_DIR}/corpus/csv")
set(_xodr_seeds "${CMAKE_CURRENT_SOURCE_DIR}/corpus/xodr" "${PROJECT_SOURCE_DIR}/roads/opendrive")
set(_gpx_seeds "${CMAKE_CURRENT_SOURCE_DIR}/corpus/gpx")
set(_gpx_dict "${CMAKE_CURRENT_SOURCE_DIR}/gpx.dict")
foreach(kind state record manifest summary)
  set(_${kind}_seeds "${CMAKE_CURRENT_SOURCE_DIR}/corpus/${kind}")
  set(_${kind}_dict "${CMAKE_CURRENT_SOURCE_DIR}/json.dict")
endforeach()
set(_yaml_dict "${CMAKE_CURRENT_SOURCE_DIR}/yaml.dict")
set(_csv_dict "${CMAKE_CURRENT_SOURCE_DIR}/csv.dict")
set(_xodr_dict "${CMAKE_CURRENT_SOURCE_DIR}/xodr.dict")
foreach(kind ${_kinds})
  add_test(NAME fuzz.${kind}
    COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/run-fuzz.sh" "$<TARGET_FILE:fuzz_${kind}>"
      "${IWDSIM_FUZZ_SECONDS}" "${CMAKE_CURRENT_BINARY_DIR}/run-${kind}"
      "${_${kind}_dict}" ${_${kind}_seeds})
  math(EXPR _timeout "${IWDSIM_FUZZ_SECONDS} + 120")
  set_tests_properties(fuzz.${kind} PROPERTIES TIMEOUT ${_timeout})
endforeach()
