# Programs: every program is built into build/bin/.
add_executable(hudsim hudsim.cpp)
target_link_libraries(hudsim PRIVATE hudsim_engine hudsim_physics_plugin hudsim_hud hudsim_dsl CLI11::CLI11 spdlog::spdlog)
target_compile_definitions(hudsim PRIVATE HUDSIM_CONTENT_DIR="${HUDSIM_SOURCE_DIR}/content")
