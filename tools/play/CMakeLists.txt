# `hudsim play`: the trainee's window (tools/play/play_window.h).
#   hudsim_play   the parts without a window, tested in tests/play/: the device mapping, the input
#                 script, the synthesiser and SDL's audio device, the washout filter, the UDP link
#   the window    SDL window, devices, the physics thread's session, screens: built into hudsim
add_library(hudsim_play STATIC play_input_map.cpp play_input_script.cpp play_synth.cpp play_audio.cpp play_washout.cpp
            play_motion_link.cpp)
target_include_directories(hudsim_play PUBLIC ${HUDSIM_SOURCE_DIR})
target_link_libraries(hudsim_play PUBLIC hudsim_engine hudsim_dsl SDL2::SDL2 fmt::fmt)
set(HUDSIM_PLAY_WINDOW_SOURCES
    ${CMAKE_CURRENT_SOURCE_DIR}/play_session.cpp ${CMAKE_CURRENT_SOURCE_DIR}/play_window.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/play_devices.cpp ${CMAKE_CURRENT_SOURCE_DIR}/play_screens.cpp PARENT_SCOPE)

# How often the machine itself takes a real-time thread's CPU for longer than h (no physics in it):
# the baseline of play's overruns (README, `hudsim play`).
add_executable(platform_jitter platform_jitter.cpp)
add_test(NAME platform_jitter.runs_and_refuses_bad_arguments COMMAND sh -c
  "$<TARGET_FILE:platform_jitter> 1 100 && ! $<TARGET_FILE:platform_jitter> 0.5 2>&1 && ! $<TARGET_FILE:platform_jitter> 10 abc 2>&1")
set_tests_properties(platform_jitter.runs_and_refuses_bad_arguments PROPERTIES LABELS play
  PASS_REGULAR_EXPRESSION "platform_jitter: 1 s, .*gaps over 1300 us.*SECONDS must be a number in 1..86400, got '0.5'.*SPIN_US must be a number in 10..1200, got 'abc'")
