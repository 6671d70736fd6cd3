// The last-resort handler of the programs' main(): whatever escapes (an exception no layer caught,
// out of memory) ends the program with its name, what failed, a hint and exit code 2 (bad input,
// as documented in README), never with a bare `std::bad_alloc` or an abort.
#pragma once

#include <cxxabi.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <new>
#include <typeinfo>

namespace hudsim::tools {

inline const char*& last_resort_program() {
  static const char* name = "hudsim";
  return name;
}

inline void report_last_resort(const char* program, const char* what, const char* type) {
  int status = 0;
  char* readable = abi::__cxa_demangle(type, nullptr, nullptr, &status);
  std::fprintf(stderr, "%s: error: %s (%s)\n", program, what, status == 0 && readable ? readable : type);
  std::free(readable);
  std::fprintf(stderr,
               "%s: hint: the input may be too large or malformed; check it with hudlint (the content "
               "language's limits are listed in dsl/REFERENCE.md) and report the file if hudlint passes it\n",
               program);
}

// Reports the exception being handled (call it inside a catch block or with a current exception).
inline void report_current_exception(const char* program) {
  try {
    throw;
  } catch (const std::bad_alloc&) {
    report_last_resort(program, "out of memory: the input asks for more than this machine has", "std::bad_alloc");
  } catch (const std::exception& x) {
    report_last_resort(program, x.what(), typeid(x).name());
  } catch (...) {
    report_last_resort(program, "an unknown exception", "unknown");
  }
}

// Runs body() (returning the exit code); anything escaping it is reported and gives exit 2.
template <class F>
int run_guarded(const char* program, F&& body) {
  last_resort_program() = program;
  // Exceptions that cannot reach this frame (thrown from a noexcept function or another thread).
  std::set_terminate([] {
    const char* p = last_resort_program();
    if (std::current_exception()) report_current_exception(p);
    else report_last_resort(p, "terminated without an exception", "std::terminate");
    std::_Exit(2);
  });
  try {
    return body();
  } catch (...) {
    report_current_exception(program);
  }
  return 2;
}

}  // namespace hudsim::tools
