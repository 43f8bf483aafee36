# The Python module iwdsim (docs/python.md): the package python/iwdsim (pure Python) around the
# extension iwdsim._iwdsim, which binds the C++ libraries (sessions, scenarios, batch runs,
# campaigns). The build tree holds the package in build/<preset>/python/iwdsim, importable with
# PYTHONPATH=build/<preset>/python; `cmake --install` puts it under IWDSIM_PYTHON_INSTALL_DIR and
# the road presets under share/iwdsim, where the package finds them (iwdsim/__init__.py).
file(GLOB _py_src CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
pybind11_add_module(iwdsim_python MODULE ${_py_src})
set_target_properties(iwdsim_python PROPERTIES OUTPUT_NAME _iwdsim
  LIBRARY_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/python/iwdsim")
target_link_libraries(iwdsim_python PRIVATE iwdsim_campaign iwdsim_report iwdsim_io
  iwdsim_warnings)

# The package's Python files beside the extension, copied at every build.
file(GLOB _py_files CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/iwdsim/*.py")
set(_py_copies "")
foreach(_f IN LISTS _py_files)
  get_filename_component(_name "${_f}" NAME)
  set(_to "${PROJECT_BINARY_DIR}/python/iwdsim/${_name}")
  add_custom_command(OUTPUT "${_to}" COMMAND "${CMAKE_COMMAND}" -E copy "${_f}" "${_to}"
    DEPENDS "${_f}" VERBATIM)
  list(APPEND _py_copies "${_to}")
endforeach()
add_custom_target(iwdsim_python_files DEPENDS ${_py_copies})
add_dependencies(iwdsim_python iwdsim_python_files)

set(IWDSIM_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE STRING
  "Where cmake --install puts the Python package iwdsim, relative to the prefix")
install(TARGETS iwdsim_python LIBRARY DESTINATION "${IWDSIM_PYTHON_INSTALL_DIR}/iwdsim")
install(FILES ${_py_files} DESTINATION "${IWDSIM_PYTHON_INSTALL_DIR}/iwdsim")
# Road presets (found by the package), and the shipped scenarios with what they name.
foreach(_data roads scenarios vehicles motors cycles)
  install(DIRECTORY "${PROJECT_SOURCE_DIR}/${_data}/" DESTINATION "share/iwdsim/${_data}")
endforeach()

# The Python tests (python/tests), with the module and the command line of this build.
if(BUILD_TESTING AND NOT IWDSIM_FUZZ)
  add_test(NAME python.pytest
    COMMAND "${Python_EXECUTABLE}" -m pytest "${CMAKE_CURRENT_SOURCE_DIR}/tests" -q
      -p no:cacheprovider
    WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
  set_tests_properties(python.pytest PROPERTIES TIMEOUT 600
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;IWDSIM_EXE=$<TARGET_FILE:iwdsim>")
endif()
