# Programs: every program is built into build/bin/.
add_subdirectory(report)
add_subdirectory(replay)
add_subdirectory(results)
add_subdirectory(lsp)
# The play window: SDL2 (window, devices, audio), OpenGL through libepoxy, a physics thread.
find_package(SDL2 REQUIRED CONFIG)
find_package(Threads REQUIRED)
pkg_check_modules(PLAY_EPOXY REQUIRED IMPORTED_TARGET epoxy)
add_subdirectory(play)
# The one content check of every program (tools/content_check.h): dsl's checks plus the physics
# builders' and the HUD's, injected into the load.
add_library(hudsim_content_check STATIC content_check.cpp)
target_link_libraries(hudsim_content_check PUBLIC hudsim_physics hudsim_hud hudsim_dsl fmt::fmt)
target_include_directories(hudsim_content_check PUBLIC ${HUDSIM_SOURCE_DIR})
# hudsim = hudsim.cpp + one file per subcommand (cmd_*.cpp).
file(GLOB HUDSIM_COMMANDS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
file(GLOB HUDSIM_BATCH CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/batch/*.cpp)
add_executable(hudsim hudsim.cpp scenario_job.cpp scene_view.cpp ${HUDSIM_COMMANDS} ${HUDSIM_BATCH}
               ${HUDSIM_PLAY_WINDOW_SOURCES})
target_link_libraries(hudsim PRIVATE hudsim_content_check hudsim_engine hudsim_physics_plugin hudsim_hud hudsim_scene hudsim_dsl hudsim_report hudsim_replay
                      hudsim_results hudsim_play SDL2::SDL2 PkgConfig::PLAY_EPOXY opencv_videoio CLI11::CLI11 spdlog::spdlog
                      Threads::Threads)
target_compile_definitions(hudsim PRIVATE HUDSIM_CONTENT_DIR="${HUDSIM_SOURCE_DIR}/content")
target_include_directories(hudsim PRIVATE ${HUDSIM_SOURCE_DIR})

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/hudlint.cpp)
  add_executable(hudlint hudlint.cpp)
  target_link_libraries(hudlint PRIVATE hudsim_content_check hudsim_dsl hudsim_hud hudsim_lsp CLI11::CLI11)
  target_compile_definitions(hudlint PRIVATE HUDSIM_CONTENT_DIR="${HUDSIM_SOURCE_DIR}/content")
  target_include_directories(hudlint PRIVATE ${HUDSIM_SOURCE_DIR})
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/hudsnap.cpp)
  add_executable(hudsnap hudsnap.cpp scene_view.cpp)
  target_link_libraries(hudsnap PRIVATE hudsim_content_check hudsim_engine hudsim_physics_plugin hudsim_replay hudsim_dsl hudsim_hud hudsim_scene
                        opencv_imgcodecs opencv_highgui opencv_videoio CLI11::CLI11)
  target_compile_definitions(hudsnap PRIVATE HUDSIM_CONTENT_DIR="${HUDSIM_SOURCE_DIR}/content")
  target_include_directories(hudsnap PRIVATE ${HUDSIM_SOURCE_DIR})
  # Command-line checks: frames are written; an unknown signal is a file:line:col error (exit 2).
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/hudsnap_ok.csv "time, engine.speed [rpm], bucket.mass\n0, 1500, 450\n0.5, 2300, 0\n")
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/hudsnap_bad.csv "time, engine.sped\n0, 1\n")
  add_test(NAME hudsnap.renders_frames
           COMMAND hudsnap ${HUDSIM_SOURCE_DIR}/content/hud/default.hud --signals ${CMAKE_CURRENT_BINARY_DIR}/hudsnap_ok.csv
                   --out ${CMAKE_CURRENT_BINARY_DIR}/hudsnap_frames --size 640x360)
  set_tests_properties(hudsnap.renders_frames PROPERTIES PASS_REGULAR_EXPRESSION "2 frames written")
  add_test(NAME hudsnap.unknown_signal
           COMMAND hudsnap ${HUDSIM_SOURCE_DIR}/content/hud/default.hud --signals ${CMAKE_CURRENT_BINARY_DIR}/hudsnap_bad.csv
                   --out ${CMAKE_CURRENT_BINARY_DIR}/hudsnap_frames)
  # A signals file is read like content (never a device, never unbounded); a column's unit must have
  # its signal's dimension (the machine's sensor: engine.speed is an angular velocity).
  add_test(NAME hudsnap.signals_from_a_device COMMAND sh -c
    "$<TARGET_FILE:hudsnap> ${HUDSIM_SOURCE_DIR}/content/hud/default.hud --signals /dev/zero --out ${CMAKE_CURRENT_BINARY_DIR}/hudsnap_frames 2>&1; echo exit=$?")
  set_tests_properties(hudsnap.signals_from_a_device PROPERTIES TIMEOUT 10
    PASS_REGULAR_EXPRESSION "/dev/zero: error: cannot read the signals file: it is not a regular file \\(a device, a pipe or a socket\\)\nexit=2")
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/hudsnap_kg.csv "time, engine.speed [kg]\n0, 1500\n")
  add_test(NAME hudsnap.unit_of_another_dimension COMMAND sh -c
    "$<TARGET_FILE:hudsnap> ${HUDSIM_SOURCE_DIR}/content/hud/default.hud --signals ${CMAKE_CURRENT_BINARY_DIR}/hudsnap_kg.csv --out ${CMAKE_CURRENT_BINARY_DIR}/hudsnap_frames 2>&1; echo exit=$?")
  set_tests_properties(hudsnap.unit_of_another_dimension PROPERTIES
    PASS_REGULAR_EXPRESSION "hudsnap_kg.csv:1:7: error: 'engine.speed' is angular velocity, but the unit 'kg' is mass\nexit=2")
  # The compact HUD's states: frames named by the CSV's time; a sensor the layout does not draw is a note.
  add_test(NAME hudsnap.compact_states COMMAND sh -c
    "rm -rf hudsnap_compact && $<TARGET_FILE:hudsnap> ${HUDSIM_SOURCE_DIR}/content/scenarios/compact.scenario --signals ${HUDSIM_SOURCE_DIR}/content/inputs/compact_states.csv --out hudsnap_compact --size 640x360 2>&1; echo exit=$?; ls hudsnap_compact"
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(hudsnap.compact_states PROPERTIES PASS_REGULAR_EXPRESSION
    "compact_states.csv:6:158: note: 'hydraulics.pressure' is not drawn by this layout; ignored\nhudsnap: 3 frames written to hudsnap_compact\nexit=0\nframe_t0000.000s.png\nframe_t0010.000s.png\nframe_t0020.100s.png\n$")
  # The preview opens (Qt's offscreen platform: no display needed), draws a few frames and closes.
  add_test(NAME hudsnap.preview_offscreen COMMAND sh -c
    "$<TARGET_FILE:hudsnap> ${HUDSIM_SOURCE_DIR}/content/scenarios/compact.scenario --preview --preview-frames 3 --size 320x180 2>/dev/null; echo exit=$?")
  set_tests_properties(hudsnap.preview_offscreen PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen"
                       PASS_REGULAR_EXPRESSION "exit=0")
  # The instructor's preview of a task: the task's gauges, highlights and messages.
  add_test(NAME hudsnap.task_preview
           COMMAND hudsnap ${HUDSIM_SOURCE_DIR}/content/scenarios/default.scenario --task approach
                   --signals ${CMAKE_CURRENT_BINARY_DIR}/hudsnap_ok.csv --out ${CMAKE_CURRENT_BINARY_DIR}/hudsnap_task --size 640x360)
  set_tests_properties(hudsnap.task_preview PROPERTIES PASS_REGULAR_EXPRESSION "2 frames written")
  add_test(NAME hudsnap.unknown_task
           COMMAND hudsnap ${HUDSIM_SOURCE_DIR}/content/scenarios/default.scenario --task aproach
                   --signals ${CMAKE_CURRENT_BINARY_DIR}/hudsnap_ok.csv --out ${CMAKE_CURRENT_BINARY_DIR}/hudsnap_task)
  set_tests_properties(hudsnap.unknown_task PROPERTIES
                       PASS_REGULAR_EXPRESSION "--task: the scenario has no task 'aproach' \\(its tasks: approach, lower")
  # The scenario's 3D scene under the HUD (headless OpenGL); an unknown camera is named (exit 2).
  add_test(NAME hudsnap.camera_cabin
           COMMAND hudsnap ${HUDSIM_SOURCE_DIR}/content/scenarios/default.scenario --camera cabin
                   --signals ${CMAKE_CURRENT_BINARY_DIR}/hudsnap_ok.csv --out ${CMAKE_CURRENT_BINARY_DIR}/hudsnap_scene --size 320x240)
  set_tests_properties(hudsnap.camera_cabin PROPERTIES PASS_REGULAR_EXPRESSION "2 frames written"
                       ENVIRONMENT "MESA_SHADER_CACHE_DIR=${CMAKE_BINARY_DIR}/mesa_shader_cache")
  add_test(NAME hudsnap.unknown_camera COMMAND sh -c
    "$<TARGET_FILE:hudsnap> ${HUDSIM_SOURCE_DIR}/content/scenarios/default.scenario --camera driver --signals ${CMAKE_CURRENT_BINARY_DIR}/hudsnap_ok.csv --out ${CMAKE_CURRENT_BINARY_DIR}/hudsnap_scene 2>&1; echo exit=$?")
  set_tests_properties(hudsnap.unknown_camera PROPERTIES
                       PASS_REGULAR_EXPRESSION "unknown camera 'driver' \\(the cameras: cabin, chase, top\\)\nexit=2")
  set_tests_properties(hudsnap.unknown_signal PROPERTIES
                       PASS_REGULAR_EXPRESSION "hudsnap_bad.csv:1:7: error: unknown signal 'engine.sped'; did you mean 'engine.speed'")
endif()

# Command-line checks of hudsim (the main job, record + replay, bad arguments exit 2).
add_test(NAME hudsim.main_job COMMAND hudsim WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(hudsim.main_job PROPERTIES LABELS tools FIXTURES_SETUP main_report
  PASS_REGULAR_EXPRESSION "hudsim: success after [0-9.]+ s simulated.*score [0-9.]+ \\(passed\\).*report in hudsim-report")
# The scene view: PNG frames of scene + HUD at the frame rate, a video, a bad camera name (exit 2).
set(mesa_env "MESA_SHADER_CACHE_DIR=${CMAKE_BINARY_DIR}/mesa_shader_cache")
add_test(NAME hudsim.run.scene_frames COMMAND sh -c
  "rm -rf scene_frames && $<TARGET_FILE:hudsim> run --until 2 --frames scene_frames --camera chase --frame-rate 5 --frame-size 320x240 > scene_frames.txt; cat scene_frames.txt; ls scene_frames | wc -l"
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(hudsim.run.scene_frames PROPERTIES LABELS tools ENVIRONMENT "${mesa_env}"
  PASS_REGULAR_EXPRESSION "scene: 10 frames \\(chase camera, 320x240, [^)]+\\).*\n10\n$")
add_test(NAME hudsim.run.scene_video COMMAND sh -c
  "rm -f scene_video.avi && $<TARGET_FILE:hudsim> run --until 1 --video scene_video.avi --camera top --frame-size 320x240 --quiet; test -s scene_video.avi && echo video written"
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(hudsim.run.scene_video PROPERTIES LABELS tools ENVIRONMENT "${mesa_env}" PASS_REGULAR_EXPRESSION "video written")
add_test(NAME hudsim.run.unknown_camera COMMAND sh -c
  "$<TARGET_FILE:hudsim> run --until 1 --frames scene_bad --camera driver 2>&1; echo exit=$?"
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(hudsim.run.unknown_camera PROPERTIES LABELS tools
  PASS_REGULAR_EXPRESSION "hudsim: error: --camera: unknown camera 'driver' \\(the cameras: cabin, chase, top\\)\nexit=2")
# No GL context (glvnd finds no EGL vendor, as on a machine without Mesa's EGL): said, with the packages, exit 2.
add_test(NAME hudsim.run.no_gl_context COMMAND sh -c
  "__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent.json $<TARGET_FILE:hudsim> run --until 1 --frames scene_no_gl 2>&1; echo exit=$?"
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(hudsim.run.no_gl_context PROPERTIES LABELS tools PASS_REGULAR_EXPRESSION
  "hudsim: error: the scene view needs OpenGL 3.3: EGL has no surfaceless platform.*install the Debian packages libegl1 libegl-mesa0 libgl1 libgl1-mesa-dri.*\nexit=2")
# The main job's report: the summary's keys, its sand balance, the plots and the page.
add_test(NAME hudsim.main_job_report COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_summary.py ${CMAKE_BINARY_DIR}/hudsim-report)
set_tests_properties(hudsim.main_job_report PROPERTIES LABELS tools FIXTURES_REQUIRED main_report)
# The compact tractor completes the same task with the autopilot (content only, no C++).
add_test(NAME hudsim.run.compact_autopilot COMMAND sh -c
  "$<TARGET_FILE:hudsim> run ${HUDSIM_SOURCE_DIR}/content/scenarios/compact.scenario --quiet --report compact-report; test $? -eq 0 && python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_summary.py compact-report"
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(hudsim.run.compact_autopilot PROPERTIES LABELS tools PASS_REGULAR_EXPRESSION "compact-report: ok: outcome success")
# The variants end in their breakdowns (exit 1), after the tractor has driven (at 5 s or later: not a
# jolt at the start).
foreach(variant short_fuel:out_of_fuel side_slope:rollover)
  string(REPLACE ":" ";" parts ${variant})
  list(GET parts 0 file)
  list(GET parts 1 breakdown)
  add_test(NAME hudsim.run.${file} COMMAND sh -c
    "$<TARGET_FILE:hudsim> run ${HUDSIM_SOURCE_DIR}/content/scenarios/${file}.scenario --quiet > run_${file}.txt; rc=$?; cat run_${file}.txt; grep -Eq 'breakdown [(]${breakdown}[)] after ([5-9]|[1-9][0-9]+)[.]' run_${file}.txt && test $rc -eq 1"
    WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  set_tests_properties(hudsim.run.${file} PROPERTIES LABELS tools)
endforeach()
add_test(NAME hudsim.record_replay COMMAND sh -c
  "$<TARGET_FILE:hudsim> run --until 5 --record hudsim_test.rec --quiet; $<TARGET_FILE:hudsim> replay hudsim_test.rec"
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(hudsim.record_replay PROPERTIES LABELS tools PASS_REGULAR_EXPRESSION "replay OK")
foreach(bad "run --duration -1" "run --bogus" "run --driver /nonexistent.csv" "replay" "no-such-command"
            "run --driver ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt" "replay ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt")
  string(REPLACE "${CMAKE_CURRENT_SOURCE_DIR}/" "" name "${bad}")
  string(MAKE_C_IDENTIFIER "${name}" name)
  add_test(NAME hudsim.bad_args.${name} COMMAND sh -c "$<TARGET_FILE:hudsim> ${bad}; test $? -eq 2")
  set_tests_properties(hudsim.bad_args.${name} PROPERTIES LABELS tools)
endforeach()

# hudsim simulate / model-info on the shipped mechanisms: exit 0 on success, 2 on bad input,
# 3 on a numerical failure (with a message naming the joint).
set(mech ${HUDSIM_SOURCE_DIR}/content/mechanisms)
add_test(NAME hudsim.simulate.four_bar COMMAND sh -c
  "$<TARGET_FILE:hudsim> simulate ${mech}/four_bar.machine --duration 1 --csv simulate_four_bar.csv --every 100 && head -n 1 simulate_four_bar.csv"
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(hudsim.simulate.four_bar PROPERTIES LABELS tools
  PASS_REGULAR_EXPRESSION "^t,crank_pivot,crank_coupler,rocker_pivot,energy,closure_error")
# Lagrange multipliers: the energy at t = 0 and after 10 s equals the closed form of the crank at
# 90 degrees at rest: C = (x, y) from |C - (0, 0.3)| = 1 and |C - (1, 0)| = 0.8 gives
# 1.09 y^2 - 0.219 y - 0.506775 = 0, y = (0.219 + sqrt(2.2575)) / 2.18, and with 1 kg rods
# E = 9.81 (0.15 + (0.3 + y) / 2 + y / 2) = 9.81 (0.3 + y) = 10.68974 J (to 1e-9 at the start,
# 1e-6 after 10 s). The last row is at exactly t = 10 s (7692 steps of 1.3 ms and a 0.4 ms one).
add_test(NAME hudsim.simulate.four_bar_lagrange COMMAND sh -c
  "$<TARGET_FILE:hudsim> simulate ${mech}/four_bar.machine --duration 10 --loop lagrange --csv simulate_four_bar_lagrange.csv --every 7692 && awk -F, 'NR == 2 { e0 = $(NF - 1) } END { e = 9.81 * (0.3 + (0.219 + sqrt(2.2575)) / 2.18); d0 = e0 - e; d1 = $(NF - 1) - e; if (d0 < 0) d0 = -d0; if (d1 < 0) d1 = -d1; printf \"t_end %s E_closed %.10f dE0 %.2e dE %.2e\\n\", $1, e, d0, d1; if ($1 == 10 && d0 < 1e-9 && d1 < 1e-6) print \"energy OK\" }' simulate_four_bar_lagrange.csv"
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(hudsim.simulate.four_bar_lagrange PROPERTIES LABELS tools PASS_REGULAR_EXPRESSION "energy OK")
# simulate lands on the duration: 10 s at h = 1.3 ms ends at t = 10, not 9.9996.
add_test(NAME hudsim.simulate.ends_at_duration COMMAND sh -c
  "$<TARGET_FILE:hudsim> simulate ${mech}/four_bar.machine --duration 10 --step 1.3e-3 --every 1000000 | tail -n 1"
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(hudsim.simulate.ends_at_duration PROPERTIES LABELS tools PASS_REGULAR_EXPRESSION "^10,")
# ALI3-P exists only with the trapezoidal rule: the combination with rk4 is an error (exit 2) that
# points at the file's loop_closure entry, or names the command-line option that made it.
add_test(NAME hudsim.simulate.ali3p_with_rk4_in_the_file COMMAND sh -c
  "sed 's/loop_closure = penalty/loop_closure = ali3p/' ${mech}/four_bar.machine > four_bar_rk4_ali3p.machine && $<TARGET_FILE:hudsim> simulate four_bar_rk4_ali3p.machine --duration 1 2>&1 >/dev/null; echo exit=$?"
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(hudsim.simulate.ali3p_with_rk4_in_the_file PROPERTIES LABELS tools
  PASS_REGULAR_EXPRESSION "four_bar_rk4_ali3p.machine:10:5: error\\[E029\\]: loop_closure = ali3p needs integrator = trapezoidal.*exit=2")
add_test(NAME hudsim.simulate.ali3p_with_rk4_from_the_command_line COMMAND sh -c
  "$<TARGET_FILE:hudsim> simulate ${mech}/four_bar.machine --duration 1 --loop ali3p 2>&1 >/dev/null; echo exit=$?")
set_tests_properties(hudsim.simulate.ali3p_with_rk4_from_the_command_line PROPERTIES LABELS tools
  PASS_REGULAR_EXPRESSION "error: --loop ali3p needs the trapezoidal integrator, not integrator = rk4 \\(.*four_bar.machine:9:5\\).*exit=2")
add_test(NAME hudsim.simulate.numerical_failure COMMAND sh -c
  "$<TARGET_FILE:hudsim> simulate ${mech}/spring_mass.machine --duration 1000 --step 0.9 > /dev/null; test $? -eq 3")
set_tests_properties(hudsim.simulate.numerical_failure PROPERTIES LABELS tools)
add_test(NAME hudsim.simulate.failure_message COMMAND sh -c
  "$<TARGET_FILE:hudsim> simulate ${mech}/spring_mass.machine --duration 1000 --step 0.9 2>&1 >/dev/null")
set_tests_properties(hudsim.simulate.failure_message PROPERTIES LABELS tools WILL_FAIL FALSE
  PASS_REGULAR_EXPRESSION "numerical failure: t = [0-9.]+ s: divergence .* at joint 'rail' \\(body 'block'\\)")
add_test(NAME hudsim.model_info.json COMMAND hudsim model-info ${mech}/four_bar.machine --json)
set_tests_properties(hudsim.model_info.json PROPERTIES LABELS tools
  PASS_REGULAR_EXPRESSION "\"constraints\": 5,[^}]*\"dynamic_constraints\": 2,[^}]*\"dof\": *1")
# Numeric options are checked before anything runs: a step below the mechanism's 1e-7 s (1e-300 used
# to overflow the step count, write t = 0 and exit 0), and more than 1e9 steps, are errors (exit 2).
add_test(NAME hudsim.simulate.tiny_step COMMAND sh -c
  "$<TARGET_FILE:hudsim> simulate ${mech}/pendulum.machine --duration 1 --step 1e-300 2>&1; echo exit=$?")
set_tests_properties(hudsim.simulate.tiny_step PROPERTIES LABELS tools
  PASS_REGULAR_EXPRESSION "--step: '1e-300' is outside \\[1e-07, 1\\].*exit=2")
add_test(NAME hudsim.simulate.too_many_steps COMMAND sh -c
  "$<TARGET_FILE:hudsim> simulate ${mech}/pendulum.machine --duration 1e6 --step 1e-6 2>&1; echo exit=$?")
set_tests_properties(hudsim.simulate.too_many_steps PROPERTIES LABELS tools TIMEOUT 20
  PASS_REGULAR_EXPRESSION "error: --duration 1e\\+06 s at a step of 1e-06 s is 1e\\+12 steps; at most 1e\\+09 are allowed.*exit=2")
# hudlint's JSON and SARIF are valid JSON for any input: NUL bytes, control characters and invalid
# UTF-8 in strings and outside them (decoded as strict UTF-8 and parsed back by Python's json module).
foreach(fmt json sarif)
  add_test(NAME hudlint.${fmt}_is_valid_json_for_hostile_text COMMAND sh -c
    "$<TARGET_FILE:hudlint> --format ${fmt} ${HUDSIM_SOURCE_DIR}/tests/dsl/golden/string_control_characters.in ${HUDSIM_SOURCE_DIR}/tests/dsl/golden/text_invalid_utf8_outside_strings.in | python3 -c 'import json,sys; d=json.loads(sys.stdin.buffer.read().decode(\"utf-8\")); print(\"parsed\", len(d) if isinstance(d, list) else len(d[\"runs\"][0][\"results\"]))'")
  set_tests_properties(hudlint.${fmt}_is_valid_json_for_hostile_text PROPERTIES LABELS tools PASS_REGULAR_EXPRESSION "parsed [1-9]")
endforeach()
# The whole tractor: model-info counts the paper's structure; box_on_ground rests on its floor
# (z = 0.1 m - m g / K = 0.0990 m) instead of falling through it (the contact section is assembled).
add_test(NAME hudsim.model_info.tractor COMMAND hudsim model-info ${HUDSIM_SOURCE_DIR}/content/machines/tractor.machine --json)
set_tests_properties(hudsim.model_info.tractor PROPERTIES LABELS tools
  PASS_REGULAR_EXPRESSION "\"bodies\": 13,\n  \"joints\": 15,.*\"cut_joints\": 3,.*\"dof\": 9,")
add_test(NAME hudsim.model_info.compact COMMAND hudsim model-info ${HUDSIM_SOURCE_DIR}/content/machines/compact_tractor.machine --json)
set_tests_properties(hudsim.model_info.compact PROPERTIES LABELS tools
  PASS_REGULAR_EXPRESSION "\"bodies\": 13,\n  \"joints\": 15,.*\"cut_joints\": 3,.*\"dof\": 9,")
add_test(NAME hudsim.simulate.box_on_ground COMMAND sh -c
  "$<TARGET_FILE:hudsim> simulate ${mech}/box_on_ground.machine --duration 2 --every 20000 | tail -n 1"
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(hudsim.simulate.box_on_ground PROPERTIES LABELS tools
  PASS_REGULAR_EXPRESSION "^2,[^,]+,[^,]+,0\\.0990[0-9]*,")
add_test(NAME hudsim.simulate.tractor COMMAND sh -c
  "$<TARGET_FILE:hudsim> simulate ${HUDSIM_SOURCE_DIR}/content/machines/tractor.machine --duration 2 --every 1000 | tail -n 1"
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(hudsim.simulate.tractor PROPERTIES LABELS tools PASS_REGULAR_EXPRESSION "^2,")
# The tractor in the sand yard: the sand field is simulated (it used to be refused).
add_test(NAME hudsim.simulate.tractor_in_sand_yard COMMAND sh -c
  "$<TARGET_FILE:hudsim> simulate ${HUDSIM_SOURCE_DIR}/content/machines/tractor.machine --world ${HUDSIM_SOURCE_DIR}/content/worlds/sand_yard.world --duration 1 --every 1000 | tail -n 1"
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(hudsim.simulate.tractor_in_sand_yard PROPERTIES LABELS tools PASS_REGULAR_EXPRESSION "^1,")
add_test(NAME hudsim.run.compact COMMAND hudsim run ${HUDSIM_SOURCE_DIR}/content/scenarios/compact.scenario --until 8)
set_tests_properties(hudsim.run.compact PROPERTIES LABELS tools
  PASS_REGULAR_EXPRESSION "on the machine 'Compact tractor with front loader'.*state hash: 0x[0-9a-f]+")
foreach(bad "simulate /nonexistent.machine --duration 1"
            "simulate ${mech}/four_bar.machine --duration -1"
            "simulate ${mech}/four_bar.machine --duration 1 --integrator euler"
            "simulate ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt --duration 1" "model-info /nonexistent.machine")
  string(REPLACE "${mech}/" "" name "${bad}")
  string(REPLACE "${HUDSIM_SOURCE_DIR}/content/" "" name "${name}")
  string(REPLACE "${CMAKE_CURRENT_SOURCE_DIR}/" "" name "${name}")
  string(MAKE_C_IDENTIFIER "${name}" name)
  add_test(NAME hudsim.bad_input.${name} COMMAND sh -c "$<TARGET_FILE:hudsim> ${bad}; test $? -eq 2")
  set_tests_properties(hudsim.bad_input.${name} PROPERTIES LABELS tools)
endforeach()

# Replay that says what differs (tools/replay/replay_check.h). Each test copies the content to its
# own folder, records a short run there, changes something and replays.
set(replay_dir ${CMAKE_BINARY_DIR}/replay_cli_tests)
set(hs $<TARGET_FILE:hudsim>)
set(copy "rm -rf $name && mkdir -p $name && cp -r ${HUDSIM_SOURCE_DIR}/content $name/content")
# (a short run ends before the goal: exit 1, so the recording's presence is the test)
set(record "${hs} run $name/content/scenarios/default.scenario --until 3 --record $name/run.rec > /dev/null; test -f $name/run.rec")
# A comment added to the machine file: the file is named with both hashes, and the run is still bit-identical.
add_test(NAME hudsim.replay.names_the_edited_file COMMAND sh -c
  "name=edited_comment; ${copy} && ${record} && echo '// a comment' >> $name/content/machines/tractor.machine && ${hs} replay $name/run.rec; echo exit=$?"
  WORKING_DIRECTORY ${replay_dir})
set_tests_properties(hudsim.replay.names_the_edited_file PROPERTIES LABELS tools PASS_REGULAR_EXPRESSION
  "content file edited_comment/content/machines/tractor.machine changed since the recording \\(hash 0x[0-9a-f]+ vs 0x[0-9a-f]+ recorded\\).*[0-9]+ identical, 0 differ.*replay OK.*exit=0")
# A heavier cabin: named, then the drift of each signal (largest deviation, when, first deviation), exit 1.
add_test(NAME hudsim.replay.reports_drift COMMAND sh -c
  "name=edited_mass; ${copy} && ${record} && sed -i 's/body cabin       { mass = 600 kg/body cabin       { mass = 601 kg/' $name/content/machines/tractor.machine && ${hs} replay $name/run.rec --report $name/report; echo exit=$?; grep -c max_deviation $name/report/summary.json"
  WORKING_DIRECTORY ${replay_dir})
set_tests_properties(hudsim.replay.reports_drift PROPERTIES LABELS tools PASS_REGULAR_EXPRESSION
  "tractor.machine changed since the recording.*drift against the recorded trace \\([0-9]+ rows at 5 Hz, [0-9]+ signals\\): [0-9]+ identical, [1-9][0-9]* differ.*largest deviation +at +first deviated at\n  joint\\.[a-z_]+\\.position +[0-9.e+-]+ rad.*replay MISMATCH.*report written to.*exit=1\n[1-9]")
# The recorded flavour faked (x86-64-v3 <-> baseline): said plainly; the run itself is still identical.
add_test(NAME hudsim.replay.names_the_build_flavour COMMAND sh -c
  "name=flavour; ${copy} && ${record} && sed -i -e 's/^build x86-64-v3/build TMP/; s/^build baseline/build x86-64-v3/; s/^build TMP/build baseline/' $name/run.rec && grep '^build' $name/run.rec && ${hs} replay $name/run.rec; echo exit=$?"
  WORKING_DIRECTORY ${replay_dir})
set_tests_properties(hudsim.replay.names_the_build_flavour PROPERTIES LABELS tools PASS_REGULAR_EXPRESSION
  "build ([a-z0-9-]+) ([^\n]+)\nhudsim replay: recorded on [a-z0-9-]+ [^\n]+, replaying on [a-z0-9-]+ [^\n]+: results may differ in the last bits.*replay OK.*exit=0")
# A version 1 recording (no program, build, content or trace) still replays, and says what it lacks.
add_test(NAME hudsim.replay.reads_version_1 COMMAND sh -c
  "name=v1; ${copy} && ${record} && sed -e '1s/2$/1/' -e '/^program /d' -e '/^build /d' -e '/^content /d' -e '/^trace /,$d' $name/run.rec > $name/v1.rec && ${hs} replay $name/v1.rec; echo exit=$?"
  WORKING_DIRECTORY ${replay_dir})
set_tests_properties(hudsim.replay.reads_version_1 PROPERTIES LABELS tools PASS_REGULAR_EXPRESSION
  "the recording is version 1: it names no content hashes.*replay OK.*exit=0")
# A recording claiming 2^40 steps: a located error, exit 2, nothing reserved.
add_test(NAME hudsim.replay.huge_step_count COMMAND sh -c
  "name=huge; ${copy} && ${record} && sed -i 's/^steps .*/steps 1099511627776/' $name/run.rec && ${hs} replay $name/run.rec; echo exit=$?"
  WORKING_DIRECTORY ${replay_dir})
set_tests_properties(hudsim.replay.huge_step_count PROPERTIES LABELS tools PASS_REGULAR_EXPRESSION
  "run.rec:4:7: error: steps 1099511627776 at h = [0-9.e-]+ s are [0-9.e+]+ h of simulated time; a recording holds at most 48 h\nexit=2")
# The report of a replay: every file, and summary.json readable by Python's json module.
add_test(NAME hudsim.replay.writes_the_report COMMAND sh -c
  "name=report; ${copy} && ${record} && ${hs} replay $name/run.rec --report $name/report > /dev/null && ls $name/report && python3 -c 'import json, sys; d = json.load(open(sys.argv[1])); print(\"outcome\", d[\"outcome\"], \"p99\", d[\"step_time_us\"][\"p99\"] > 0)' $name/report/summary.json"
  WORKING_DIRECTORY ${replay_dir})
set_tests_properties(hudsim.replay.writes_the_report PROPERTIES LABELS tools PASS_REGULAR_EXPRESSION
  "bucket_height_tilt.png\nbucket_mass.png\npath.png\nreport.html\nsignals.csv\nstep_time.png\nsummary.json\noutcome replay_identical p99 True")
# A folder with a recording and its content, replayed from elsewhere: the scenario is found next to the recording.
add_test(NAME hudsim.replay.finds_the_scenario_next_to_the_recording COMMAND sh -c
  "name=moved; ${copy} && cd $name && ${hs} run content/scenarios/default.scenario --until 2 --record run.rec > /dev/null; cd .. && ${hs} replay $name/run.rec; echo exit=$?"
  WORKING_DIRECTORY ${replay_dir})
set_tests_properties(hudsim.replay.finds_the_scenario_next_to_the_recording PROPERTIES LABELS tools PASS_REGULAR_EXPRESSION
  "the recorded scenario content/scenarios/default.scenario is not here; using moved/content/scenarios/default.scenario \\(next to the recording\\).*are as recorded.*replay OK.*exit=0")
file(MAKE_DIRECTORY ${replay_dir})

# `hudsim play` under Xvfb (started by the test) with SDL's dummy audio driver: a scripted attempt,
# twice, exits as run does, writes its report, and ends in the same state; bad input exits 2.
set(play_env "MESA_SHADER_CACHE_DIR=${CMAKE_BINARY_DIR}/mesa_shader_cache;SDL_AUDIODRIVER=dummy")
add_test(NAME hudsim.play.xvfb_script COMMAND sh ${HUDSIM_SOURCE_DIR}/tests/play/play_xvfb_test.sh $<TARGET_FILE:hudsim>
         ${HUDSIM_SOURCE_DIR}/tests/play/play_session.script ${CMAKE_CURRENT_SOURCE_DIR}/check_summary.py
         ${CMAKE_BINARY_DIR}/play_xvfb)
set_tests_properties(hudsim.play.xvfb_script PROPERTIES LABELS play ENVIRONMENT "${play_env}" TIMEOUT 120
  PASS_REGULAR_EXPRESSION "hudsim play: goal_missed after 4.0 s simulated.*step time over 3077 steps.*frames: [1-9][0-9]* at.*play under Xvfb: OK")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/play_bad.script "0 key Up down\n1.5 key Upp up\n")
add_test(NAME hudsim.play.bad_script COMMAND sh -c
  "$<TARGET_FILE:hudsim> play --input-script ${CMAKE_CURRENT_BINARY_DIR}/play_bad.script 2>&1; echo exit=$?")
set_tests_properties(hudsim.play.bad_script PROPERTIES LABELS play
  PASS_REGULAR_EXPRESSION "play_bad.script:2:9: error: unknown key 'Upp' \\(did you mean 'Up'\\?\\)\nexit=2")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/play_bad.controls "hudsim 1 controls\ncontrols \"bad\" {\n  key Up { control = throttel }\n}\n")
add_test(NAME hudsim.play.bad_controls COMMAND sh -c
  "$<TARGET_FILE:hudsim> play --controls ${CMAKE_CURRENT_BINARY_DIR}/play_bad.controls 2>&1; echo exit=$?")
set_tests_properties(hudsim.play.bad_controls PROPERTIES LABELS play
  PASS_REGULAR_EXPRESSION "play_bad.controls:3:22: error\\[E016\\]: 'throttel' is not a valid value for 'control'.*did you mean 'throttle'.*exit=2")
add_test(NAME hudsim.play.no_display COMMAND sh -c
  "env -u DISPLAY -u WAYLAND_DISPLAY SDL_VIDEODRIVER=x11 $<TARGET_FILE:hudsim> play --input-script ${HUDSIM_SOURCE_DIR}/tests/play/play_session.script 2>&1; echo exit=$?")
set_tests_properties(hudsim.play.no_display PROPERTIES LABELS play
  PASS_REGULAR_EXPRESSION "hudsim play: error: SDL cannot open the video subsystem.*xvfb-run -a hudsim play.*xvfb and xauth.*\nexit=2")

# One checking path: on a file hudlint rejects, model-info, simulate and hudsnap exit 2 and print
# exactly hudlint's diagnostics (then one summary line); a machine that imports a world is refused
# by all of them.
set(checks_dir ${CMAKE_CURRENT_BINARY_DIR}/checks)
file(MAKE_DIRECTORY ${checks_dir})
file(WRITE ${checks_dir}/bad_inertia.machine "hudsim 1 machine\nmachine \"m\" {\n  mechanism {\n    body plate { mass = 1 kg  inertia = (1, 1, 5) kg m^2 }\n    joint pin revolute { parent = ground  child = plate }\n  }\n  sensors {\n    sensor plate.angle { unit = \"deg\"  doc = \"plate angle\"  range = -180..180 deg  measure joint { joint = pin } }\n  }\n}\n")
file(WRITE ${checks_dir}/bad_inertia.hud "hudsim 1 hud\nimport \"bad_inertia.machine\"\nhud \"h\" {\n  gauge a digital { source = plate.angle  at = (0.5, 0.5)  size = 0.05 }\n}\n")
file(WRITE ${checks_dir}/bad_inertia.scenario "hudsim 1 scenario\nimport \"bad_inertia.machine\"\nimport \"bad_inertia.hud\"\nscenario \"s\" {\n  goal = plate.angle >= 10 deg\n  task turn \"Turn\" { done when plate.angle >= 10 deg }\n}\n")
file(WRITE ${checks_dir}/yard.world "hudsim 1 world\nworld \"w\" { }\n")
file(WRITE ${checks_dir}/imports_world.machine "hudsim 1 machine\nimport \"yard.world\"\nmachine \"m\" {\n  mechanism {\n    body b { mass = 1 kg  inertia = (1, 1, 1) kg m^2 }\n    joint pin revolute { parent = ground  child = b }\n  }\n}\n")

foreach(case "model_info;bad_inertia.machine;$<TARGET_FILE:hudsim> model-info"
             "simulate;bad_inertia.machine;$<TARGET_FILE:hudsim> simulate --duration 1"
             "hudsnap;bad_inertia.hud;$<TARGET_FILE:hudsnap> --signals ${CMAKE_CURRENT_BINARY_DIR}/hudsnap_ok.csv --out snap_checks"
             "run;bad_inertia.scenario;$<TARGET_FILE:hudsim> run"
             "hudsnap_scenario;bad_inertia.scenario;$<TARGET_FILE:hudsnap> --signals ${CMAKE_CURRENT_BINARY_DIR}/hudsnap_ok.csv --out snap_checks"
             "model_info_import;imports_world.machine;$<TARGET_FILE:hudsim> model-info"
             "simulate_import;imports_world.machine;$<TARGET_FILE:hudsim> simulate --duration 1")
  list(GET case 0 name)
  list(GET case 1 file)
  list(GET case 2 program)
  add_test(NAME checks.refused_like_hudlint.${name} COMMAND sh -c
    "$<TARGET_FILE:hudlint> ${file} > lint_${name}.txt 2>/dev/null; lint=$?; grep -o 'error.E0[0-9][0-9].: .*' lint_${name}.txt; echo lint=$lint; ${program} ${file} > /dev/null 2> prog_${name}.txt; echo program=$?; head -n -1 prog_${name}.txt | diff lint_${name}.txt - && echo same-diagnostics; tail -n 1 prog_${name}.txt"
    WORKING_DIRECTORY ${checks_dir})
  set_tests_properties(checks.refused_like_hudlint.${name} PROPERTIES LABELS "tools;checks"
    PASS_REGULAR_EXPRESSION "^error\\[E0(20|41)\\][^\n]*\nlint=1\nprogram=2\nsame-diagnostics\n[a-z -]+: 1 error in ${file} \\(hudlint reports the same\\)\n$")
endforeach()
# A blow-up is a numerical failure (exit 3), never inf or NaN in the CSV: a finite 1e300 kg block at
# 1e10 m/s has an energy beyond a double (main wrote `0,0,inf,0`); the state check stops it at t = 0.
file(WRITE ${checks_dir}/huge_energy.machine "hudsim 1 machine\nmachine \"m\" {\n  mechanism {\n    gravity = (0, 0, 0) m/s^2\n    body block { mass = 1e300 kg  inertia = (1e300, 1e300, 1e300) kg m^2 }\n    joint rail prismatic { parent = ground  child = block  velocity = [1e10 m/s] }\n  }\n}\n")
add_test(NAME checks.simulate_blow_up_is_not_written COMMAND sh -c
  "$<TARGET_FILE:hudsim> simulate huge_energy.machine --duration 0.01 --csv huge_energy.csv; echo exit=$?; grep -ci 'inf\\|nan' huge_energy.csv"
  WORKING_DIRECTORY ${checks_dir})
set_tests_properties(checks.simulate_blow_up_is_not_written PROPERTIES LABELS "tools;checks"
  PASS_REGULAR_EXPRESSION "numerical failure: t = 0 s: divergence .* at joint 'rail' \\(body 'block'\\)\nexit=3\n0\n$")

# Start-up: hudlint opens OpenCV's image decoders (and through them GDAL's ~140 libraries) only
# when content reads an image (hud/image/image_file.h): not for a machine, yes for the default
# scenario, whose HUD shows the fuel pump image.
add_test(NAME hudlint.loads_the_image_decoders_only_for_images COMMAND sh -c
  "echo machine $(LD_DEBUG=files $<TARGET_FILE:hudlint> ${HUDSIM_SOURCE_DIR}/content/machines/tractor.machine 2>&1 >/dev/null | grep -c 'file=.*imgcodecs') scenario $(LD_DEBUG=files $<TARGET_FILE:hudlint> ${HUDSIM_SOURCE_DIR}/content/scenarios/default.scenario 2>&1 >/dev/null | grep -c 'file=.*hudsim_imgcodecs.so .*dynamically loaded')")
set_tests_properties(hudlint.loads_the_image_decoders_only_for_images PROPERTIES LABELS tools
  PASS_REGULAR_EXPRESSION "^machine 0 scenario [1-9]")
# ODE and assimp are modules opened on first use too (hud/image/lazy_module.h): a mechanism without
# contact or meshes never opens them, the tractor (contact boxes, meshes) opens both.
add_test(NAME hudlint.loads_ode_and_assimp_only_for_contact_and_meshes COMMAND sh -c
  "echo pendulum $(LD_DEBUG=files $<TARGET_FILE:hudlint> ${HUDSIM_SOURCE_DIR}/content/mechanisms/pendulum.machine 2>&1 >/dev/null | grep -c 'file=.*\\(libode\\|libassimp\\|hudsim_ode\\|hudsim_assimp\\)') tractor $(LD_DEBUG=files $<TARGET_FILE:hudlint> ${HUDSIM_SOURCE_DIR}/content/machines/tractor.machine 2>&1 >/dev/null | grep -c 'file=.*hudsim_\\(ode\\|assimp\\).so .*dynamically loaded')")
set_tests_properties(hudlint.loads_ode_and_assimp_only_for_contact_and_meshes PROPERTIES LABELS tools
  PASS_REGULAR_EXPRESSION "^pendulum 0 tractor 2")
