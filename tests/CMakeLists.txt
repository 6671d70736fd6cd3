include(GoogleTest)
# One test program per library; one test file per source file (tests/<area>/<source>_test.cpp).
function(hudsim_test_area area)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/*_test.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${area}_tests ${sources})
  target_link_libraries(${area}_tests PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
  target_include_directories(${area}_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${area}_tests PRIVATE
    HUDSIM_CONTENT_DIR="${HUDSIM_SOURCE_DIR}/content"
    HUDSIM_TESTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    HUDSIM_BUILD_DIR="${CMAKE_BINARY_DIR}")
  gtest_discover_tests(${area}_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${area})
endfunction()

hudsim_test_area(engine hudsim_engine)
hudsim_test_area(dsl hudsim_dsl)
hudsim_test_area(physics hudsim_physics hudsim_physics_plugin)
hudsim_test_area(hud hudsim_hud)
hudsim_test_area(report hudsim_report opencv_imgcodecs)
hudsim_test_area(replay hudsim_replay)
hudsim_test_area(play hudsim_play)

# The scene view on the headless GL context (Mesa's llvmpipe through EGL; no X server, no GPU).
file(GLOB scene_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scene/*_test.cpp)
add_executable(scene_tests ${scene_test_sources} ${HUDSIM_SOURCE_DIR}/tools/scene_view.cpp)
target_link_libraries(scene_tests PRIVATE hudsim_scene hudsim_physics_plugin hudsim_replay hudsim_engine
                      opencv_imgcodecs opencv_imgproc opencv_videoio GTest::gtest GTest::gtest_main)
target_include_directories(scene_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(scene_tests PRIVATE
  HUDSIM_CONTENT_DIR="${HUDSIM_SOURCE_DIR}/content"
  HUDSIM_TESTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  HUDSIM_BUILD_DIR="${CMAKE_BINARY_DIR}")
# One process for all of them: the GL context and the shaders are made once (about 1 s), not once per
# test; the gtest output names the failing case.
add_test(NAME scene_tests COMMAND scene_tests)
set_tests_properties(scene_tests PROPERTIES LABELS scene
                     ENVIRONMENT "MESA_SHADER_CACHE_DIR=${CMAKE_BINARY_DIR}/mesa_shader_cache")

# Benchmarks: one program per tests/bench/*_bench.cpp, built into build/bin/.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*_bench.cpp)
foreach(src ${bench_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE hudsim_engine hudsim_physics_plugin hudsim_hud hudsim_dsl benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE HUDSIM_CONTENT_DIR="${HUDSIM_SOURCE_DIR}/content")
endforeach()
# The scene view's benchmark draws through tools/scene_view.cpp.
target_sources(scene_bench PRIVATE ${HUDSIM_SOURCE_DIR}/tools/scene_view.cpp)
target_link_libraries(scene_bench PRIVATE hudsim_scene hudsim_replay opencv_videoio)
target_include_directories(scene_bench PRIVATE ${HUDSIM_SOURCE_DIR})

# The side-by-side peer benchmark (MuJoCo, ODE dynamics, Simbody): only with -DHUDSIM_PEERS=ON.
if(HUDSIM_PEERS)
  add_subdirectory(peers)
endif()
