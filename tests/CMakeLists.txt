include(GoogleTest)
set(_all iwdsim_cli iwdsim_report iwdsim_io iwdsim_sim iwdsim_analysis iwdsim_driver iwdsim_road iwdsim_core)
foreach(folder core road driver analysis sim io report cli repo)
  iwdsim_test_folder(${folder} ${_all})
endforeach()
if(IWDSIM_WINDOW)
  iwdsim_test_folder(window iwdsim_window ${_all})
  iwdsim_test_folder(input iwdsim_input ${_all})
endif()
# After the discovered tests: short timeouts of the run-bound tests.
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES
  "${CMAKE_CURRENT_SOURCE_DIR}/bounds_timeouts.cmake")
