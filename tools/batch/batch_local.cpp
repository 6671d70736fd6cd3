#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fmt/format.h>
#include <thread>

#include "tools/batch/batch_backend.h"

namespace hudsim::tools::batch {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::string progress_line(int gathered, int total, int running, int failed, double elapsed_s) {
  const int width = 30;
  const int done = total > 0 ? gathered * width / total : 0;
  std::string bar(static_cast<size_t>(width), '-');
  for (int i = 0; i < done; ++i) bar[static_cast<size_t>(i)] = '#';
  const int s = static_cast<int>(elapsed_s);
  return fmt::format("\r[{}] {}/{} runs  {} running  {} failed  {}:{:02d}", bar, gathered, total, running, failed, s / 60,
                     s % 60);
}

namespace {

volatile sig_atomic_t g_stop = 0;  // SIGINT / SIGTERM: stop the pool (the runs in flight are killed)
void on_stop(int) { g_stop = 1; }

struct Child {
  pid_t pid = -1;
  const PlannedRun* run = nullptr;
  Clock::time_point started;
  bool killed = false;
};

// Starts `hudsim run` for one run in its own process group, its output into log.txt.
pid_t spawn(const BackendContext& c, const PlannedRun& run) {
  const fs::path dir = fs::path(c.out) / "runs" / run.id;
  std::error_code ec;
  fs::remove_all(dir, ec);  // a partial report of an earlier attempt
  fs::create_directories(dir, ec);
  const std::string log = (dir / "log.txt").string();
  std::vector<std::string> args = run_arguments(c.plan, run, dir.string(), c.results, c.key);
  args.insert(args.begin(), c.program);
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    setpgid(0, 0);
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      dup2(fd, STDOUT_FILENO);
      dup2(fd, STDERR_FILENO);
      close(fd);
    }
    const int null = open("/dev/null", O_RDONLY);
    if (null >= 0) dup2(null, STDIN_FILENO);
    execv(argv[0], argv.data());
    std::fprintf(stderr, "hudsim batch: cannot start %s: %s\n", argv[0], std::strerror(errno));
    _exit(127);
  }
  if (pid > 0) setpgid(pid, pid);  // also from the parent: no race with a kill before the child's own call
  return pid;
}

}  // namespace

int run_local(BackendContext& c, int jobs) {
  std::vector<Child> running;
  size_t next = 0;
  const auto began = Clock::now();
  auto draw = [&] {
    if (!c.progress) return;
    const int failed = c.gather.count("failed") + c.gather.count("timeout") + c.gather.count("bad_input");
    std::fputs(progress_line(c.gather.gathered(), static_cast<int>(c.plan.runs.size()), static_cast<int>(running.size()),
                             failed, std::chrono::duration<double>(Clock::now() - began).count())
                   .c_str(),
               stderr);
    std::fflush(stderr);
  };
  auto say = [&](const std::string& line) {
    if (c.progress) std::fputs("\r\033[K", stderr);
    std::fprintf(stderr, "hudsim batch: %s\n", line.c_str());
  };
  struct sigaction sa {};
  sa.sa_handler = on_stop;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  while (next < c.pending.size() || !running.empty()) {
    if (g_stop) {
      // Interrupted: the runs in flight are killed and left without a result (--resume runs them).
      for (const Child& ch : running) kill(-ch.pid, SIGKILL);
      for (const Child& ch : running) waitpid(ch.pid, nullptr, 0);
      if (c.progress) std::fputs("\n", stderr);
      std::fprintf(stderr, "hudsim batch: interrupted: %zu runs in flight killed, %zu not started; --resume runs them\n",
                   running.size(), c.pending.size() - next);
      return 130;
    }
    while (next < c.pending.size() && static_cast<int>(running.size()) < jobs) {
      const PlannedRun& run = *c.pending[next++];
      c.gather.forget(run.id);
      const pid_t pid = spawn(c, run);
      if (pid < 0) {
        say(fmt::format("{}: cannot start a process: {}", run.id, std::strerror(errno)));
        c.gather.finished(run, {RunEnd::How::kNotRun, 0, std::strerror(errno)});
        continue;
      }
      running.push_back({pid, &run, Clock::now(), false});
    }
    draw();
    // Reap what ended; kill what ran past its timeout.
    bool any = false;
    for (size_t i = 0; i < running.size();) {
      Child& ch = running[i];
      int status = 0;
      const pid_t r = waitpid(ch.pid, &status, WNOHANG);
      if (r == ch.pid) {
        RunEnd end;
        if (ch.killed) end = {RunEnd::How::kTimeout, SIGKILL, {}};
        else if (WIFSIGNALED(status)) end = {RunEnd::How::kSignalled, WTERMSIG(status), {}};
        else end = {RunEnd::How::kExited, WEXITSTATUS(status), {}};
        const std::string account = c.gather.finished(*ch.run, end);
        if (end.how != RunEnd::How::kExited || (end.code != 0 && end.code != 1)) say(account);
        running.erase(running.begin() + static_cast<long>(i));
        any = true;
        continue;
      }
      if (c.plan.timeout > 0 && !ch.killed &&
          std::chrono::duration<double>(Clock::now() - ch.started).count() > c.plan.timeout) {
        kill(-ch.pid, SIGKILL);
        ch.killed = true;
      }
      ++i;
    }
    if (!any) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  draw();
  if (c.progress) std::fputs("\n", stderr);
  return 0;
}

}  // namespace hudsim::tools::batch
