// `hudlint --lsp` as an editor starts it: the program on pipes, framed JSON-RPC messages in, framed
// answers out, a garbled frame in the middle, exit code 0 after shutdown and exit.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "tools/lsp/lsp_transport.h"
#include "tools/lsp/lsp_uri.h"

using nlohmann::json;
using namespace hudsim::lsp;

namespace {

struct ProgramRun {
  std::string out;
  int exit_code = -1;
};

// Runs `hudlint --lsp`, writes `input` to its stdin, closes it and reads its stdout to the end.
ProgramRun run_hudlint_lsp(const std::string& input) {
  ProgramRun run;
  int to_child[2], from_child[2];
  if (pipe(to_child) != 0 || pipe(from_child) != 0) return run;
  const pid_t pid = fork();
  if (pid == 0) {
    dup2(to_child[0], 0);
    dup2(from_child[1], 1);
    close(to_child[1]);
    close(from_child[0]);
    const std::string program = std::string(HUDSIM_BUILD_DIR) + "/bin/hudlint";
    execl(program.c_str(), program.c_str(), "--lsp", static_cast<char*>(nullptr));
    _exit(127);
  }
  close(to_child[0]);
  close(from_child[1]);
  // The answers are small against a pipe's buffer: write everything, then read.
  for (size_t done = 0; done < input.size();) {
    const ssize_t n = write(to_child[1], input.data() + done, input.size() - done);
    if (n <= 0) break;
    done += static_cast<size_t>(n);
  }
  close(to_child[1]);
  char buffer[65536];
  for (ssize_t n; (n = read(from_child[0], buffer, sizeof buffer)) > 0;) run.out.append(buffer, static_cast<size_t>(n));
  close(from_child[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

std::vector<json> messages(const std::string& stream) {
  std::istringstream in(stream);
  std::vector<json> out;
  std::string body, problem;
  while (read_message(in, body, problem) == ReadStatus::Message) out.push_back(json::parse(body));
  return out;
}

TEST(HudlintLsp, ServesAnEditorOverPipes) {
  const std::string uri = path_to_uri(std::string(HUDSIM_CONTENT_DIR) + "/scenarios/lsp_pipe.scenario");
  const std::string text =
      "hudsim 1 scenario\nimport \"../machines/tractor.machine\"\nimport \"../hud/default.hud\"\n"
      "scenario \"pipe\" {\n  goal = fuel.level < 5 %\n  flibbertigibbet = 1\n}\n";
  const json init = {{"jsonrpc", "2.0"}, {"id", 1}, {"method", "initialize"}, {"params", {{"capabilities", json::object()}}}};
  const json opened = {{"jsonrpc", "2.0"},
                       {"method", "textDocument/didOpen"},
                       {"params", {{"textDocument", {{"uri", uri}, {"languageId", "hudsim"}, {"version", 1}, {"text", text}}}}}};
  const json hover = {{"jsonrpc", "2.0"},
                      {"id", 2},
                      {"method", "textDocument/hover"},
                      {"params", {{"textDocument", {{"uri", uri}}}, {"position", {{"line", 4}, {"character", 3}}}}}};
  const std::string input = frame(init.dump()) + frame(R"({"jsonrpc":"2.0","method":"initialized","params":{}})") +
                            "Content-Length: 5\r\n\r\n{oops" + frame(opened.dump()) + frame(hover.dump()) +
                            frame(R"({"jsonrpc":"2.0","id":3,"method":"shutdown"})") + frame(R"({"jsonrpc":"2.0","method":"exit"})");
  const ProgramRun run = run_hudlint_lsp(input);
  EXPECT_EQ(run.exit_code, 0) << run.out;
  const std::vector<json> got = messages(run.out);
  ASSERT_GE(got.size(), 5u) << run.out;
  EXPECT_EQ(got[0]["id"], 1);
  EXPECT_EQ(got[0]["result"]["capabilities"]["positionEncoding"], "utf-16");
  EXPECT_EQ(got[1]["error"]["code"], -32700);  // the garbled frame
  bool diagnostics = false, hovered = false, shut = false;
  for (const json& m : got) {
    if (m.value("method", "") == "textDocument/publishDiagnostics" && m["params"]["uri"] == uri) {
      ASSERT_EQ(m["params"]["diagnostics"].size(), 1u) << m.dump(2);
      const json& d = m["params"]["diagnostics"][0];
      EXPECT_EQ(d["code"], "E012");
      EXPECT_EQ(d["range"], json::parse(R"({"start": {"line": 5, "character": 2}, "end": {"line": 5, "character": 17}})"));
      const std::string message = d["message"];
      const std::string head = "unknown key 'flibbertigibbet' in 'scenario'\nnote: expected one of: ";
      EXPECT_EQ(message.substr(0, head.size()), head);  // the note follows the message
      diagnostics = true;
    }
    if (m.contains("id") && m["id"] == 2) {
      EXPECT_NE(m["result"]["contents"]["value"].get<std::string>().find("the scenario is won when this holds"), std::string::npos);
      hovered = true;
    }
    if (m.contains("id") && m["id"] == 3) shut = m.contains("result") && m["result"].is_null();
  }
  EXPECT_TRUE(diagnostics && hovered && shut) << run.out;
}

TEST(HudlintLsp, EndOfInputWithoutShutdownExitsWithOne) {
  const ProgramRun run = run_hudlint_lsp(frame(R"({"jsonrpc":"2.0","id":1,"method":"initialize","params":{}})"));
  EXPECT_EQ(run.exit_code, 1);
  const std::vector<json> got = messages(run.out);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_TRUE(got[0].contains("result"));
}

}  // namespace
