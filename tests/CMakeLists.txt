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
hudsim_test_area(physics hudsim_physics hudsim_physics_plugin opencv_imgcodecs)
hudsim_test_area(hud hudsim_hud opencv_imgcodecs)
hudsim_test_area(report hudsim_report opencv_imgcodecs)
hudsim_test_area(replay hudsim_replay)
hudsim_test_area(results hudsim_results)
hudsim_test_area(play hudsim_play)
# The language server, in-process and through `hudlint --lsp` on pipes (so the program is built first).
hudsim_test_area(lsp hudsim_lsp hudsim_content_check)
add_dependencies(lsp_tests hudlint)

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
# The language server's benchmark drives tools/lsp/.
target_link_libraries(lsp_bench PRIVATE hudsim_lsp)
# The scene view's benchmark draws through tools/scene_view.cpp.
target_sources(scene_bench PRIVATE ${HUDSIM_SOURCE_DIR}/tools/scene_view.cpp)
target_link_libraries(scene_bench PRIVATE hudsim_scene hudsim_replay opencv_videoio)
target_include_directories(scene_bench PRIVATE ${HUDSIM_SOURCE_DIR})
# The report's benchmark writes the instructor's report of a synthetic 10-minute run.
target_link_libraries(report_bench PRIVATE hudsim_report)
target_include_directories(report_bench PRIVATE ${HUDSIM_SOURCE_DIR})

# The side-by-side peer benchmark (MuJoCo, ODE dynamics, Simbody): only with -DHUDSIM_PEERS=ON.
if(HUDSIM_PEERS)
  add_subdirectory(peers)
endif()

# hudsim batch and the results database (tools/batch/, tools/results/). Every test names its own
# results database (--results or the batch's DIR/results.db): nothing is written into $HOME.
set(hs $<TARGET_FILE:hudsim>)
set(batch_dir ${CMAKE_CURRENT_SOURCE_DIR}/batch)
set(check_batch python3 ${batch_dir}/check_batch.py)
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/batch_tests)
# Four runs on the local pool; --resume then runs none of them again; a second batch into the same
# folder without --resume is refused (exit 2).
add_test(NAME batch.local COMMAND sh -c
  "rm -rf local; ${hs} batch ${batch_dir}/four_runs.batch --jobs 2 --out local; ${check_batch} local completed=4; ${hs} batch ${batch_dir}/four_runs.batch --out local --resume; ${hs} batch ${batch_dir}/four_runs.batch --out local; echo exit=$?"
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR}/batch_tests)
set_tests_properties(batch.local PROPERTIES LABELS batch PASS_REGULAR_EXPRESSION
  "'Four short runs': 4 runs, 4 completed \\(0 passed\\), 0 failed, 0 timed out.*local: ok: \\{'completed': 4\\}.*4 of 4 runs have results; running the other 0.*already holds 4 results of this batch: add --resume.*exit=2")
# A broken scenario: its runs are marked bad_input with the loader's message, the rest completes;
# --resume runs only the two that failed (and they fail again).
add_test(NAME batch.bad_runs_go_on COMMAND sh -c
  "rm -rf bad && ${hs} batch ${batch_dir}/bad_runs.batch --jobs 2 --out bad; echo exit=$?; ${check_batch} bad completed=2 bad_input=2; ${hs} batch ${batch_dir}/bad_runs.batch --out bad --resume; echo exit=$?"
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR}/batch_tests)
set_tests_properties(batch.bad_runs_go_on PROPERTIES LABELS batch PASS_REGULAR_EXPRESSION
  "r0002 bad_input: bad input \\(exit 2\\): [^\n]*broken.scenario:3:8: error\\[E018\\]: imported file '[^']*no_such.machine' not found.*4 runs, 2 completed \\(0 passed\\), 2 failed, 0 timed out.*exit=1\nbad: ok.*2 of 4 runs have results; running the other 2.*exit=1")
# Runs past their timeout are killed and marked timeout; the batch ends.
add_test(NAME batch.timeout COMMAND sh -c
  "rm -rf timeout && ${hs} batch ${batch_dir}/timeout.batch --jobs 2 --out timeout; echo exit=$?; ${check_batch} timeout timeout=2"
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR}/batch_tests)
set_tests_properties(batch.timeout PROPERTIES LABELS batch TIMEOUT 60 PASS_REGULAR_EXPRESSION
  "r0000 timeout: killed after the timeout of 1 s.*2 runs, 0 completed \\(0 passed\\), 0 failed, 2 timed out.*exit=1\ntimeout: ok")
# An unknown value path: the file is refused with file:line:col and a suggestion, nothing runs.
add_test(NAME batch.unknown_value_path COMMAND sh -c
  "${hs} batch ${batch_dir}/bad_path.batch --out bad_path 2>&1; echo exit=$?; test -e bad_path/results.csv || echo nothing ran"
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR}/batch_tests)
set_tests_properties(batch.unknown_value_path PROPERTIES LABELS batch PASS_REGULAR_EXPRESSION
  "bad_path.batch:5:30: error\\[E037\\]: unknown value path 'machine.vehicle.fuel.tnk': no key 'tnk' in 'fuel'.*help: did you mean 'tank'\\?.*exit=2\nnothing ran")
# The Slurm backend on a single-node Slurm the test starts itself (root; skipped without slurm-wlm
# and munge), and the local backend on the same batch: the same state hashes.
add_test(NAME batch.slurm COMMAND ${batch_dir}/slurm_batch_test.sh ${hs} ${batch_dir}/four_runs.batch ${CMAKE_BINARY_DIR}/batch_tests/slurm)
set_tests_properties(batch.slurm PROPERTIES LABELS batch SKIP_RETURN_CODE 77 TIMEOUT 120)
# hudsim run --trainee/--results and hudsim progress: two attempts stored and listed, the plot drawn.
add_test(NAME results.run_and_progress COMMAND sh -c
  "rm -f progress.db* progress.png; ${hs} run --until 2 --quiet --trainee ana --results progress.db; ${hs} run --until 3 --seed 5 --quiet --trainee ana --results progress.db; ${hs} progress --trainee ana --results progress.db --plot progress.png && test -s progress.png && ${hs} progress --trainee bob --results progress.db; echo exit=$?"
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR}/batch_tests)
set_tests_properties(results.run_and_progress PROPERTIES LABELS batch PASS_REGULAR_EXPRESSION
  "2 attempts of ana \\(progress.db\\)\n *# +started \\(UTC\\).*\n +1  [0-9T:-]+Z  Move 1.5 t of sand +goal_missed +[0-9.]+  no .*\n +2  [0-9T:-]+Z  Move 1.5 t of sand .*plot written to progress.png\nhudsim progress: no attempts of 'bob' in progress.db \\(its trainees: ana\\)\nexit=1")
# A database file that is not one: a clear message and exit 2, for progress and before a run.
add_test(NAME results.corrupt_database COMMAND sh -c
  "head -c 8192 /dev/urandom > junk.db; ${hs} progress --trainee ana --results junk.db; echo exit=$?; ${hs} run --until 1 --quiet --trainee ana --results junk.db; echo exit=$?"
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR}/batch_tests)
set_tests_properties(results.corrupt_database PROPERTIES LABELS batch PASS_REGULAR_EXPRESSION
  "hudsim progress: error: junk.db: not a results database: file is not a database\nexit=2\nhudsim: error: junk.db: not a results database: file is not a database\nexit=2")
# kill -9 of a hudsim run in the middle of its run: the database holds the two runs committed
# before, intact.
add_test(NAME results.survives_kill_9 COMMAND sh -c
  "rm -f killed.db*; ${hs} run --until 1 --quiet --trainee k --results killed.db; ${hs} run --until 1 --quiet --trainee k --results killed.db; ${hs} run --until 600 --quiet --trainee k --results killed.db & pid=$!; sleep 2; kill -9 $pid; wait $pid; echo killed=$?; python3 -c 'import sqlite3, sys; d = sqlite3.connect(sys.argv[1]); print(d.execute(\"PRAGMA integrity_check\").fetchone()[0], d.execute(\"SELECT count(*) FROM runs\").fetchone()[0], \"runs\", d.execute(\"SELECT count(*) FROM score_parts\").fetchone()[0] > 0)' killed.db"
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR}/batch_tests)
set_tests_properties(results.survives_kill_9 PROPERTIES LABELS batch PASS_REGULAR_EXPRESSION "killed=137\nok 2 runs True")

# The one checking path with the builders' check injected (tools/content_check.h): the build-check
# goldens (tests/dsl/golden_build) and the programs' agreement with hudlint.
hudsim_test_area(checks hudsim_content_check)
