# What a recording depends on (content hashes, program version, build arithmetic, a signal
# trace) and the replay that reports what differs; the generic part of a run report.
set(HUDSIM_BUILD_INFO_H ${CMAKE_BINARY_DIR}/generated/hudsim_build_info.h)
set(build_info_args -DSRC=${HUDSIM_SOURCE_DIR} -DOUT=${HUDSIM_BUILD_INFO_H} -DVERSION=${PROJECT_VERSION}
    "-DCOMPILER=${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}" -P ${HUDSIM_SOURCE_DIR}/cmake/build_info.cmake)
execute_process(COMMAND ${CMAKE_COMMAND} ${build_info_args})  # the header exists before the first build
add_custom_target(hudsim_build_info COMMAND ${CMAKE_COMMAND} ${build_info_args} BYPRODUCTS ${HUDSIM_BUILD_INFO_H}
                  COMMENT "hudsim version and compiler")

add_library(hudsim_replay STATIC replay_check.cpp)
add_dependencies(hudsim_replay hudsim_build_info)
target_include_directories(hudsim_replay PUBLIC ${HUDSIM_SOURCE_DIR} PRIVATE ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(hudsim_replay PUBLIC hudsim_content_check hudsim_engine hudsim_physics_plugin hudsim_dsl hudsim_report fmt::fmt)
target_compile_definitions(hudsim_replay PRIVATE HUDSIM_CONTENT_DIR="${HUDSIM_SOURCE_DIR}/content")
