# Layering (docs/architecture.md): core (pure models, integrator) <- road, driver, analysis
# <- sim (sessions) <- io (files) <- report <- campaign <- cli.
iwdsim_library(iwdsim_core core SUNDIALS::arkode_shared SUNDIALS::nvecserial_shared)
iwdsim_library(iwdsim_road road iwdsim_core)
iwdsim_library(iwdsim_driver driver iwdsim_core iwdsim_road)
iwdsim_library(iwdsim_analysis analysis iwdsim_core)
iwdsim_library(iwdsim_sim sim iwdsim_core iwdsim_road iwdsim_driver iwdsim_analysis fmt::fmt)
iwdsim_library(iwdsim_io io iwdsim_sim iwdsim_core iwdsim_road iwdsim_driver iwdsim_analysis yaml-cpp
  nlohmann_json::nlohmann_json fmt::fmt pugixml::pugixml OpenSSL::Crypto PkgConfig::PROJ)
iwdsim_library(iwdsim_report report iwdsim_io iwdsim_analysis nlohmann_json::nlohmann_json fmt::fmt)
include(${PROJECT_SOURCE_DIR}/cmake/report_js.cmake)  # echarts + report JS/CSS compiled in
if(IWDSIM_WINDOW)
  # Input devices of the real-time front end (keyboard, gamepad, wheel, force feedback).
  iwdsim_library(iwdsim_input input iwdsim_core iwdsim_io SDL2::SDL2)
endif()
# Campaigns: many sessions on threads, or across machines over MPI (docs/campaigns.md).
iwdsim_library(iwdsim_campaign campaign iwdsim_io iwdsim_report Boost::headers fmt::fmt)
if(IWDSIM_MPI)
  target_link_libraries(iwdsim_campaign PUBLIC MPI::MPI_CXX)
  target_compile_definitions(iwdsim_campaign PRIVATE IWDSIM_MPI=1)
endif()
iwdsim_library(iwdsim_cli cli iwdsim_io iwdsim_report iwdsim_campaign CLI11::CLI11 fmt::fmt)
if(IWDSIM_WINDOW)
  # Commands that need SDL live in cli/window/, which the folder's (non-recursive) glob leaves out;
  # IWDSIM_WINDOW tells main.cxx to register them.
  file(GLOB _window_cmds CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/cli/window/*.cpp")
  target_sources(iwdsim_cli PRIVATE ${_window_cmds})
  target_link_libraries(iwdsim_cli PUBLIC iwdsim_input iwdsim_window)
  target_compile_definitions(iwdsim_cli PUBLIC IWDSIM_WINDOW=1)
endif()

if(IWDSIM_WINDOW)
  # The window: SDL2, OpenGL 3.3 core through libepoxy, Dear ImGui as Debian ships it (static,
  # backends compiled in; their headers are in imgui/backends). SDL2 after ImGui.
  iwdsim_library(iwdsim_window window iwdsim_input iwdsim_io iwdsim_report iwdsim_sim PkgConfig::IMGUI
    SDL2::SDL2 PkgConfig::EPOXY ${CMAKE_DL_LIBS})
  target_include_directories(iwdsim_window PUBLIC "${IMGUI_INCLUDEDIR}/backends")
  target_compile_definitions(iwdsim_window PUBLIC GLM_FORCE_RADIANS)
endif()

add_executable(iwdsim cli/main.cxx)
target_link_libraries(iwdsim PRIVATE iwdsim_cli iwdsim_warnings)

# Road presets and other data are found in the source tree unless IWDSIM_DATA_DIR is set.
target_compile_definitions(iwdsim_io PRIVATE IWDSIM_DATA_DIR="${PROJECT_SOURCE_DIR}")
# The version is part of a result's run id (io::run_id).
target_compile_definitions(iwdsim_io PRIVATE IWDSIM_VERSION="${PROJECT_VERSION}")

# The build id (src/io/build_info.hpp): a hash of the sources and of the build's configuration,
# computed at every build by cmake/build_id.cmake; build_id.cpp changes only when the id does.
set(_build_id_cpp "${CMAKE_CURRENT_BINARY_DIR}/generated/build_id.cpp")
string(TOUPPER "${CMAKE_BUILD_TYPE}" _build_type_upper)
string(JOIN "|" _build_config "${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}"
  "${CMAKE_BUILD_TYPE}" "${CMAKE_CXX_FLAGS}" "${CMAKE_CXX_FLAGS_${_build_type_upper}}"
  "sanitize=${IWDSIM_SANITIZE}" "fuzz=${IWDSIM_FUZZ}" "window=${IWDSIM_WINDOW}" "mpi=${IWDSIM_MPI}"
  "sundials=${SUNDIALS_VERSION}")
add_custom_target(iwdsim_build_id
  COMMAND "${CMAKE_COMMAND}" "-DSOURCE_DIR=${PROJECT_SOURCE_DIR}" "-DOUT=${_build_id_cpp}"
    "-DCONFIG=${_build_config}" -P "${PROJECT_SOURCE_DIR}/cmake/build_id.cmake"
  BYPRODUCTS "${_build_id_cpp}"
  COMMENT "Build id of the sources"
  VERBATIM)
target_sources(iwdsim_io PRIVATE "${_build_id_cpp}")
add_dependencies(iwdsim_io iwdsim_build_id)
