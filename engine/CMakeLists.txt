# Entity-component registry, systems, scheduler, clock, signal bus, controls, recording, plugin interface.
file(GLOB ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(hudsim_engine STATIC ${ENGINE_SOURCES})
target_include_directories(hudsim_engine PUBLIC ${HUDSIM_SOURCE_DIR})
target_link_libraries(hudsim_engine PUBLIC hudsim_dsl fmt::fmt)
