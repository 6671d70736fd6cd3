# libFuzzer targets under ASan and UBSan (clang-14). A build directory of its own holds only these:
#   cmake -S . -B build-fuzz -DHUDSIM_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++-14
#   cmake --build build-fuzz            (tools/setup.sh --test does both and runs `ctest -L fuzz`)
#   content_fuzz    content of every kind as a case of files (tests/dsl/golden format)
#   recording_fuzz  recordings (engine/engine_recording.h)
#   input_fuzz      the driver's input CSV (engine/engine_input.h) and play's input scripts
#   signals_fuzz    hudsnap's signals files, CSV and JSON (hud/hud_signals_file.h)
# Each runs 60 s in CI (`ctest -L fuzz`); longer on demand (README: Fuzzing).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "HUDSIM_FUZZ needs clang (e.g. -DCMAKE_CXX_COMPILER=clang++-14)")
endif()

# Line tables only: symbolized stack traces at little compile time.
set(FUZZ_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer
    -gline-tables-only)
# Coverage (and comparison tracing) on the project's code only: not on the standard library,
# fmt or Eigen instantiated in it (fuzz_coverage_ignore.txt), which only slows every execution.
set(FUZZ_COVERAGE -fsanitize=fuzzer-no-link -fsanitize-coverage-ignorelist=${CMAKE_CURRENT_SOURCE_DIR}/fuzz_coverage_ignore.txt)

# The code under test, built once with the sanitizers: the language (dsl/), and the formats' readers
# of the engine, the HUD and play with what they call. No physics, no OpenCV.
file(GLOB FUZZ_DSL_SOURCES CONFIGURE_DEPENDS ${HUDSIM_SOURCE_DIR}/dsl/*.cpp)
set(FUZZ_CODE_SOURCES ${FUZZ_DSL_SOURCES}
    ${HUDSIM_SOURCE_DIR}/engine/engine_text.cpp ${HUDSIM_SOURCE_DIR}/engine/engine_controls.cpp
    ${HUDSIM_SOURCE_DIR}/engine/engine_signals.cpp ${HUDSIM_SOURCE_DIR}/engine/engine_input.cpp
    ${HUDSIM_SOURCE_DIR}/engine/engine_recording.cpp
    ${HUDSIM_SOURCE_DIR}/hud/hud_primitives.cpp ${HUDSIM_SOURCE_DIR}/hud/hud_signals_file.cpp
    ${HUDSIM_SOURCE_DIR}/tools/play/play_input_map.cpp ${HUDSIM_SOURCE_DIR}/tools/play/play_input_script.cpp)
add_library(hudsim_fuzz_code STATIC ${FUZZ_CODE_SOURCES})
target_include_directories(hudsim_fuzz_code PUBLIC ${HUDSIM_SOURCE_DIR})
target_link_libraries(hudsim_fuzz_code PUBLIC fmt::fmt Eigen3::Eigen)
target_compile_options(hudsim_fuzz_code PUBLIC ${FUZZ_SANITIZERS} PRIVATE ${FUZZ_COVERAGE})
target_link_options(hudsim_fuzz_code PUBLIC ${FUZZ_SANITIZERS})
# Schema fragments register themselves from static initializers: link the archive whole.
set(FUZZ_CODE "$<LINK_LIBRARY:WHOLE_ARCHIVE,hudsim_fuzz_code>")

# Dictionaries from the language's tables and seed corpora from content/ and tests/dsl/golden/.
add_executable(fuzz_corpus_gen fuzz_corpus_gen.cpp)
target_link_libraries(fuzz_corpus_gen PRIVATE ${FUZZ_CODE})
target_link_options(fuzz_corpus_gen PRIVATE -fsanitize=fuzzer-no-link)
set(FUZZ_OUT ${CMAKE_BINARY_DIR}/fuzz)
file(GLOB_RECURSE FUZZ_SEED_INPUTS CONFIGURE_DEPENDS ${HUDSIM_SOURCE_DIR}/content/*
     ${HUDSIM_SOURCE_DIR}/tests/dsl/golden/*.in)
add_custom_command(OUTPUT ${FUZZ_OUT}/content.dict ${FUZZ_OUT}/recording.dict ${FUZZ_OUT}/input.dict ${FUZZ_OUT}/signals.dict
  COMMAND fuzz_corpus_gen ${HUDSIM_SOURCE_DIR}/content ${HUDSIM_SOURCE_DIR}/tests/dsl/golden ${FUZZ_OUT}
  DEPENDS fuzz_corpus_gen ${FUZZ_SEED_INPUTS}
  COMMENT "Fuzz dictionaries and seed corpora from the schema tables, content/ and the golden cases")
add_custom_target(fuzz_corpus ALL DEPENDS ${FUZZ_OUT}/content.dict)

# One target per format; each CI test runs 60 s from the seeds, the crash inputs fixed so far
# (tests/fuzz/regressions/<name>/) and the corpus grown by earlier runs. Inputs up to 4 kB: the
# median seed is 0.5 kB, every content file but the two tractors (about 20 kB) and compact.hud fits
# whole, and the time per execution grows with the length (4 kB: 1.4x the executions of 8 kB).
foreach(name content recording input signals)
  add_executable(${name}_fuzz fuzz_${name}.cpp fuzz_options.cpp)
  target_link_libraries(${name}_fuzz PRIVATE ${FUZZ_CODE})
  target_compile_options(${name}_fuzz PRIVATE ${FUZZ_COVERAGE})
  target_link_options(${name}_fuzz PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${name}_fuzz PRIVATE HUDSIM_CONTENT_DIR="${HUDSIM_SOURCE_DIR}/content")
  add_dependencies(${name}_fuzz fuzz_corpus)
  set(corpora ${FUZZ_OUT}/corpus/${name} ${FUZZ_OUT}/seeds/${name})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
    list(APPEND corpora ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  endif()
  file(MAKE_DIRECTORY ${FUZZ_OUT}/corpus/${name})
  add_test(NAME fuzz_${name}
    COMMAND $<TARGET_FILE:${name}_fuzz> -max_total_time=60 -timeout=5 -rss_limit_mb=1024 -max_len=4096
            -dict=${FUZZ_OUT}/${name}.dict -artifact_prefix=${FUZZ_OUT}/${name}_ ${corpora})
  set_tests_properties(fuzz_${name} PROPERTIES LABELS fuzz TIMEOUT 180)
endforeach()
