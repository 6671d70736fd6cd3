# Programs: every program is built into build/bin/.
# hudsim = hudsim.cpp + one file per subcommand (cmd_*.cpp).
file(GLOB HUDSIM_COMMANDS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_executable(hudsim hudsim.cpp ${HUDSIM_COMMANDS})
target_link_libraries(hudsim PRIVATE hudsim_engine hudsim_physics_plugin hudsim_hud hudsim_dsl CLI11::CLI11 spdlog::spdlog)
target_compile_definitions(hudsim PRIVATE HUDSIM_CONTENT_DIR="${HUDSIM_SOURCE_DIR}/content")
target_include_directories(hudsim PRIVATE ${HUDSIM_SOURCE_DIR})

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/hudlint.cpp)
  add_executable(hudlint hudlint.cpp)
  target_link_libraries(hudlint PRIVATE hudsim_dsl hudsim_hud CLI11::CLI11)
  target_compile_definitions(hudlint PRIVATE HUDSIM_CONTENT_DIR="${HUDSIM_SOURCE_DIR}/content")
  target_include_directories(hudlint PRIVATE ${HUDSIM_SOURCE_DIR})
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/hudsnap.cpp)
  add_executable(hudsnap hudsnap.cpp)
  target_link_libraries(hudsnap PRIVATE hudsim_dsl hudsim_hud CLI11::CLI11)
  target_compile_definitions(hudsnap PRIVATE HUDSIM_CONTENT_DIR="${HUDSIM_SOURCE_DIR}/content")
  target_include_directories(hudsnap PRIVATE ${HUDSIM_SOURCE_DIR})
endif()

# Command-line checks of hudsim (the main job, record + replay, bad arguments exit 2).
add_test(NAME hudsim.main_job COMMAND hudsim)
set_tests_properties(hudsim.main_job PROPERTIES LABELS tools
  PASS_REGULAR_EXPRESSION "no scenario runtime yet: ran the engine's test plugin.*state hash: 0x[0-9a-f]+")
add_test(NAME hudsim.record_replay COMMAND sh -c
  "$<TARGET_FILE:hudsim> run --duration 5 --record hudsim_test.rec && $<TARGET_FILE:hudsim> replay hudsim_test.rec"
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(hudsim.record_replay PROPERTIES LABELS tools PASS_REGULAR_EXPRESSION "replay OK")
foreach(bad "run --duration -1" "run --bogus" "run --input /nonexistent.csv" "replay" "no-such-command"
            "run --input ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt" "replay ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt")
  string(REPLACE "${CMAKE_CURRENT_SOURCE_DIR}/" "" name "${bad}")
  string(MAKE_C_IDENTIFIER "${name}" name)
  add_test(NAME hudsim.bad_args.${name} COMMAND sh -c "$<TARGET_FILE:hudsim> ${bad}; test $? -eq 2")
  set_tests_properties(hudsim.bad_args.${name} PROPERTIES LABELS tools)
endforeach()
