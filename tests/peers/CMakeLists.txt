# The side-by-side peer benchmark (issue 3, item 9), built only with -DHUDSIM_PEERS=ON. Each peer is
# found here and linked to this one program only; ODE's dynamics (dWorldStep) is used nowhere else.
find_path(HUDSIM_QHULL_R_INCLUDE libqhull_r/libqhull_r.h)
if(NOT HUDSIM_QHULL_R_INCLUDE)
  message(FATAL_ERROR "HUDSIM_PEERS=ON: MuJoCo's CMake config needs qhull; install the Debian package libqhull-dev")
endif()
find_package(mujoco CONFIG QUIET)
if(NOT mujoco_FOUND)
  message(FATAL_ERROR "HUDSIM_PEERS=ON needs MuJoCo: install the Debian package libmujoco-dev (and libqhull-dev)")
endif()
find_package(Simbody CONFIG QUIET)
if(NOT Simbody_FOUND)
  message(FATAL_ERROR "HUDSIM_PEERS=ON needs Simbody: install the Debian package libsimbody-dev")
endif()
# ODE is already a project dependency (PkgConfig::ODE, the contact broadphase); libode-dev.
if(NOT TARGET PkgConfig::ODE)
  message(FATAL_ERROR "HUDSIM_PEERS=ON needs ODE: install the Debian package libode-dev")
endif()

file(GLOB peer_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(hudsim_peers ${peer_sources})
target_include_directories(hudsim_peers PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# Simbody through its CMake targets (its pkg-config file forces -std=c++11).
target_link_libraries(hudsim_peers PRIVATE hudsim_physics mujoco::mujoco SimTKsimbody SimTKmath SimTKcommon
                      PkgConfig::ODE Eigen3::Eigen)
target_compile_options(hudsim_peers PRIVATE -O3)
target_compile_definitions(hudsim_peers PRIVATE HUDSIM_SIMBODY_VERSION="${Simbody_VERSION}")
# Simbody 3.7's headers do not compile as C++20 (its index types' operator== become ambiguous with the
# C++20 reversed comparisons): that one file is C++17.
set_source_files_properties(peer_simbody.cpp PROPERTIES COMPILE_OPTIONS -std=c++17)

# A smoke run (h = 1.3 ms only) whose exit code carries the model validations (see peers_main.cpp).
add_test(NAME peers.quick COMMAND hudsim_peers --quick)
set_tests_properties(peers.quick PROPERTIES LABELS peers TIMEOUT 300)
