// hudlint PATH...: checks content files and whole scenario trees (a scenario pulls in its
// machine, world and HUD). Exit codes: 0 no errors, 1 errors (or more warnings than
// --max-warnings), 2 could not run (unreadable input, bad usage).
// hudlint --lsp: the same checks live in the author's editor, as a language server on stdin/stdout
// (tools/lsp/lsp_server.h); exit code 0 after the client's shutdown, 1 without.
#include <CLI/CLI.hpp>

#include <malloc.h>
#include <sys/mman.h>

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <string>

#include "dsl/dsl_lint.h"
#include "tools/content_check.h"
#include "tools/last_resort.h"
#include "tools/lsp/lsp_server.h"

namespace {

// A check is one short process whose phases free as much as they allocate: the parser's
// temporaries, then the lowered descriptions and the built machine. Kept in the heap (no mmap of
// large blocks, no trimming of its top), freed memory is reused rather than handed back to the
// kernel and faulted in again: on a 20,000-body chain (2.9 MB) that is 16,000 page faults fewer in
// the parse and 12,000 fewer in the lowering and the build check. The heap is also laid out on
// transparent huge pages: this virtual machine charges ~15 us for each 4 kB page fault, and the
// syntax tree of a large file is tens of MB (the 20k chain: 29,000 faults, 500 ms of a 500 ms run
// before; ~1,100 faults after). The heap is grown once, now, by an estimate of what the inputs
// need (64 bytes a byte of source, at least 64 MB of address space, at most 1 GB), and that range
// is advised as huge-page memory (THP is "madvise" on Debian). Not for --lsp, which lives as long
// as the editor. Best effort: without THP the heap is an ordinary one.
void lay_out_the_heap(const std::vector<std::string>& paths) {
  std::uintmax_t source = 0;
  for (const std::string& p : paths) {
    std::error_code ec;
    if (std::filesystem::is_regular_file(p, ec)) source += std::filesystem::file_size(p, ec);
  }
  const std::uintmax_t reserve = std::clamp<std::uintmax_t>(64 * source, std::uintmax_t{64} << 20, std::uintmax_t{1} << 30);
  mallopt(M_MMAP_MAX, 0);
  mallopt(M_TRIM_THRESHOLD, std::numeric_limits<int>::max());
  mallopt(M_TOP_PAD, static_cast<int>(reserve));
  void* volatile grow = std::malloc(1 << 20);  // the heap grows here, by the top pad (volatile: the
  std::free(grow);                             // compiler may not drop the pair)
  std::ifstream maps("/proc/self/maps");
  for (std::string line; std::getline(maps, line);) {
    if (line.find("[heap]") == std::string::npos) continue;
    std::uintptr_t begin = 0, end = 0;
    if (std::sscanf(line.c_str(), "%lx-%lx", &begin, &end) != 2) return;
    constexpr std::uintptr_t kHuge = std::uintptr_t{2} << 20;
    begin = (begin + kHuge - 1) & ~(kHuge - 1);  // whole huge pages only
    if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
    return;
  }
}

int run(int argc, char** argv) {
  CLI::App app{"hudlint: check hudsim content (machines, worlds, HUD layouts, scenarios)"};
  std::vector<std::string> paths;
  hudsim::dsl::LintOptions options;
  bool lsp = false;
  app.add_option("PATH", paths, "files or folders to check");
  app.add_flag("--lsp", lsp, "run as a language server on stdin/stdout (live diagnostics, hover, completion, go to definition in an editor)");
  app.add_flag("--strict", options.strict, "treat warnings as errors");
  app.add_option("--max-warnings", options.max_warnings, "fail (exit 1) when there are more warnings than N")
      ->check(CLI::Range(0, std::numeric_limits<int>::max()));
  app.add_option("--format", options.format, "output format: text, json or sarif (SARIF 2.1.0)")
      ->check(CLI::IsMember({"text", "json", "sarif"}));
  app.add_option("--exclude", options.exclude,
                 "leave files out of a folder run: a glob against the path below the folder or the file name "
                 "(repeatable, e.g. --exclude 'drafts/*')");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  if (lsp) {
    if (!paths.empty()) {
      std::fprintf(stderr, "hudlint: --lsp takes no PATH (the editor sends the files it opens)\n");
      return 2;
    }
    std::signal(SIGPIPE, SIG_IGN);  // an editor that goes away ends the input; writes then fail quietly
    std::ios::sync_with_stdio(false);
    // The builders' checks on open and save; the language's on every change.
    return hudsim::lsp::serve(std::cin, std::cout, hudsim::tools::content_checks());
  }
  if (paths.empty()) {
    std::fprintf(stderr, "hudlint: no input (usage: hudlint [options] PATH..., or hudlint --lsp; --help lists the options)\n");
    return 2;
  }
  lay_out_the_heap(paths);
  options.checks = hudsim::tools::content_checks();  // the builders' checks: what hudlint passes, runs
  options.leave_to_exit = true;
  std::string report, summary;
  int code = hudsim::dsl::run_hudlint(paths, options, report, summary);
  std::fputs(report.c_str(), stdout);
  std::fprintf(stderr, "%s\n", summary.c_str());
  return code;
}
}  // namespace

int main(int argc, char** argv) {
  return hudsim::tools::run_guarded("hudlint", [&] { return run(argc, argv); });
}
