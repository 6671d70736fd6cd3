# Instruction set level. The physics core is latency- and instruction-bound scalar arithmetic;
# FMA and AVX2 (x86-64-v3) cut its instruction count by a third and its time by about 40 %.
# "auto" (the default) uses x86-64-v3 when the compiler accepts it and the machine that builds
# can run it (checked by running a probe), else the generic x86-64 baseline. Binaries built
# with it run only on x86-64-v3 machines; results are bit-identical for one build, and may
# differ in the last bits between a v3 and a baseline build (FMA rounds once).
set(HUDSIM_ARCH "auto" CACHE STRING "x86-64 level: auto, x86-64-v3 or baseline")
set_property(CACHE HUDSIM_ARCH PROPERTY STRINGS auto x86-64-v3 baseline)

set(HUDSIM_ARCH_FLAGS "")
if(HUDSIM_ARCH STREQUAL "x86-64-v3")
  set(HUDSIM_ARCH_FLAGS -march=x86-64-v3)
elseif(HUDSIM_ARCH STREQUAL "auto" AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  if(NOT DEFINED HUDSIM_HOST_V3)
    set(probe ${CMAKE_BINARY_DIR}/CMakeFiles/hudsim_v3_probe.cpp)
    file(WRITE ${probe} [=[
int main() {
  __builtin_cpu_init();
  const bool v3 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") &&
                  __builtin_cpu_supports("bmi") && __builtin_cpu_supports("bmi2") &&
                  __builtin_cpu_supports("f16c") && __builtin_cpu_supports("avx");
  return v3 ? 0 : 1;
}
]=])
    try_run(run_result compile_result ${CMAKE_BINARY_DIR}/hudsim_v3_probe ${probe}
            COMPILE_DEFINITIONS -march=x86-64-v3)
    if(compile_result AND run_result EQUAL 0)
      set(HUDSIM_HOST_V3 ON CACHE INTERNAL "this machine runs x86-64-v3 code")
    else()
      set(HUDSIM_HOST_V3 OFF CACHE INTERNAL "this machine runs x86-64-v3 code")
    endif()
  endif()
  if(HUDSIM_HOST_V3)
    set(HUDSIM_ARCH_FLAGS -march=x86-64-v3)
  endif()
elseif(NOT HUDSIM_ARCH STREQUAL "baseline" AND NOT HUDSIM_ARCH STREQUAL "auto")
  message(FATAL_ERROR "HUDSIM_ARCH must be auto, x86-64-v3 or baseline (got '${HUDSIM_ARCH}')")
endif()
if(HUDSIM_ARCH_FLAGS)
  add_compile_options(${HUDSIM_ARCH_FLAGS})
  message(STATUS "hudsim: instruction set x86-64-v3 (HUDSIM_ARCH=${HUDSIM_ARCH})")
else()
  message(STATUS "hudsim: instruction set baseline x86-64 (HUDSIM_ARCH=${HUDSIM_ARCH})")
endif()
