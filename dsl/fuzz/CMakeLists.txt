# libFuzzer target for the content language. Configure with clang-14:
#   cmake -S . -B build-fuzz -DHUDSIM_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE=RelWithDebInfo
#   cmake --build build-fuzz --target dsl_fuzz
# Short CI run (ctest -R dsl_fuzz_short, 20 s) and the longer run on demand:
#   build-fuzz/bin/dsl_fuzz -max_total_time=3600 -max_len=8192 build-fuzz/dsl_fuzz_corpus ${HUDSIM_SOURCE_DIR}/content
# The corpus is seeded from content/ (every content file, prefixed by its kind byte).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "HUDSIM_FUZZ needs clang (e.g. -DCMAKE_CXX_COMPILER=clang++-14)")
endif()
set(DSL_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
# The fuzzer builds its own copy of the library with the sanitizers (coverage on dsl/ only).
file(GLOB DSL_FUZZ_LIB_SOURCES ${HUDSIM_SOURCE_DIR}/dsl/*.cpp)
add_executable(dsl_fuzz dsl_fuzz.cpp ${DSL_FUZZ_LIB_SOURCES})
target_include_directories(dsl_fuzz PRIVATE ${HUDSIM_SOURCE_DIR})
target_link_libraries(dsl_fuzz PRIVATE fmt::fmt)
target_compile_options(dsl_fuzz PRIVATE ${DSL_FUZZ_FLAGS})
target_link_options(dsl_fuzz PRIVATE ${DSL_FUZZ_FLAGS})

# Seed corpus: one file per content file, first byte = kind (0 scenario, 1 hud, 2 machine, 3 world).
set(DSL_FUZZ_CORPUS ${CMAKE_BINARY_DIR}/dsl_fuzz_corpus)
add_custom_target(dsl_fuzz_seed
  COMMAND ${CMAKE_COMMAND} -DCONTENT=${HUDSIM_SOURCE_DIR}/content -DOUT=${DSL_FUZZ_CORPUS}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/seed_corpus.cmake
  COMMENT "Seeding the dsl fuzz corpus from content/")
add_dependencies(dsl_fuzz dsl_fuzz_seed)
add_test(NAME dsl_fuzz_short
  COMMAND dsl_fuzz -max_total_time=20 -max_len=8192 -timeout=5 -rss_limit_mb=1024 ${DSL_FUZZ_CORPUS})
set_tests_properties(dsl_fuzz_short PROPERTIES LABELS "dsl;fuzz" TIMEOUT 120)
