include(GoogleTest)
set(_all iwdsim_cli iwdsim_campaign iwdsim_report iwdsim_io iwdsim_sim iwdsim_analysis iwdsim_driver iwdsim_road iwdsim_core)
foreach(folder core road driver analysis sim io report campaign repo)
  iwdsim_test_folder(${folder} ${_all})
endforeach()
if(IWDSIM_MPI)
  target_compile_definitions(test_campaign PRIVATE IWDSIM_MPI=1)  # the mpirun test
endif()
# The bad-input corpus (tests/cli/bad_input): one test per case, each bounded at 120 s.
iwdsim_test_folder(cli ${_all} TIMEOUT_OF "Corpus*" 120)
if(IWDSIM_WINDOW)
  iwdsim_test_folder(window iwdsim_window ${_all})
  iwdsim_test_folder(input iwdsim_input ${_all})
endif()
# After the discovered tests: short timeouts of the run-bound tests.
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES
  "${CMAKE_CURRENT_SOURCE_DIR}/bounds_timeouts.cmake")
