// The language server driven with JSON-RPC messages in-process, as an editor would: initialize,
// didOpen, publishDiagnostics, didChange, hover, completion, shutdown, exit; and robustness.
#include "tools/lsp/lsp_server.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "dsl/dsl.h"
#include "tools/content_check.h"
#include "tools/lsp/lsp_uri.h"

using namespace hudsim::lsp;
using nlohmann::json;

namespace {

const std::string kContent = HUDSIM_CONTENT_DIR;

// A scenario next to the shipped ones (never written to disk: the editor's text is all there is),
// with one error: time_limit given twice (E014, whose note points at the first).
const std::string kScenario = R"(hudsim 1 scenario
// A test scenario: é
import "../machines/tractor.machine"
import "../worlds/sand_yard.world"
import "../hud/default.hud"

scenario "LSP test" {
  goal = sand.moved >= 1500 kg
  time_limit = 10 min
  time_limit = 12 min
  task approach "Drive to the pile" {
    show tach, speed
    done when fuel.level <= 50 %
    advances = on
  }
}
)";

std::string content_uri(const std::string& relative) { return path_to_uri(kContent + "/" + relative); }

json request(int id, const std::string& method, json params) {
  return {{"jsonrpc", "2.0"}, {"id", id}, {"method", method}, {"params", std::move(params)}};
}
json notify(const std::string& method, json params) {
  return {{"jsonrpc", "2.0"}, {"method", method}, {"params", std::move(params)}};
}
json position(int line, int character) { return {{"line", line}, {"character", character}}; }
json at(const std::string& uri, int line, int character) {
  return {{"textDocument", {{"uri", uri}}}, {"position", position(line, character)}};
}
json range(int l0, int c0, int l1, int c1) { return {{"start", position(l0, c0)}, {"end", position(l1, c1)}}; }

json open(const std::string& uri, const std::string& text) {
  return notify("textDocument/didOpen", {{"textDocument", {{"uri", uri}, {"languageId", "hudsim"}, {"version", 1}, {"text", text}}}});
}

json initialize(Server& server, json capabilities) {
  auto out = server.handle(request(1, "initialize", {{"processId", nullptr}, {"rootUri", nullptr}, {"capabilities", capabilities}}));
  EXPECT_EQ(out.size(), 1u);
  server.handle(notify("initialized", json::object()));
  return out.empty() ? json() : out[0];
}

json editor_capabilities() {
  return {{"general", {{"positionEncodings", {"utf-16"}}}},
          {"textDocument", {{"publishDiagnostics", {{"relatedInformation", true}}}}}};
}

// A notification and then the lints it caused.
std::vector<json> send(Server& server, const json& message) {
  std::vector<json> out = server.handle(message);
  for (json& m : server.flush()) out.push_back(std::move(m));
  return out;
}

// The diagnostics published for `uri` in `messages` (the last publication); null when none was.
json published(const std::vector<json>& messages, const std::string& uri) {
  json found;
  for (const json& m : messages)
    if (m.value("method", "") == "textDocument/publishDiagnostics" && m["params"]["uri"] == uri) found = m["params"];
  return found;
}

json result_of(const std::vector<json>& messages, int id) {
  for (const json& m : messages)
    if (m.contains("id") && m["id"] == id) return m;
  return {};
}

std::vector<std::string> labels(const json& completion) {
  std::vector<std::string> out;
  for (const json& item : completion["result"]["items"]) out.push_back(item["label"].get<std::string>());
  return out;
}
bool has(const std::vector<std::string>& v, const std::string& s) { return std::find(v.begin(), v.end(), s) != v.end(); }

TEST(LspServer, DrivesAnEditingSession) {
  Server server;
  const json init = initialize(server, editor_capabilities());
  const json& caps = init["result"]["capabilities"];
  EXPECT_EQ(caps["positionEncoding"], "utf-16");
  EXPECT_EQ(caps["textDocumentSync"]["change"], 2);  // incremental
  EXPECT_EQ(caps["hoverProvider"], true);
  EXPECT_TRUE(caps.contains("completionProvider"));
  EXPECT_EQ(init["result"]["serverInfo"]["name"], "hudlint");

  // didOpen: the duplicate key is published with its range, code, message and the note's location.
  const std::string uri = content_uri("scenarios/lsp_test.scenario");
  json diags = published(send(server, open(uri, kScenario)), uri);
  ASSERT_FALSE(diags.is_null());
  EXPECT_EQ(diags["version"], 1);
  ASSERT_EQ(diags["diagnostics"].size(), 1u) << diags.dump(2);
  const json& d = diags["diagnostics"][0];
  EXPECT_EQ(d["code"], "E014");
  EXPECT_EQ(d["severity"], 1);
  EXPECT_EQ(d["source"], "hudlint");
  EXPECT_EQ(d["message"], "duplicate key 'time_limit' in 'scenario'");
  EXPECT_EQ(d["range"], range(9, 2, 9, 12));
  ASSERT_EQ(d["relatedInformation"].size(), 1u);
  EXPECT_EQ(d["relatedInformation"][0]["location"]["uri"], uri);
  EXPECT_EQ(d["relatedInformation"][0]["location"]["range"], range(8, 2, 8, 12));
  EXPECT_EQ(d["relatedInformation"][0]["message"], "note: first given here");

  // didChange (incremental): deleting the second time_limit leaves no diagnostics.
  diags = published(send(server, notify("textDocument/didChange",
                                        {{"textDocument", {{"uri", uri}, {"version", 2}}},
                                         {"contentChanges", {{{"range", range(9, 0, 10, 0)}, {"text", ""}}}}})),
                    uri);
  ASSERT_FALSE(diags.is_null());
  EXPECT_EQ(diags["version"], 2);
  EXPECT_EQ(diags["diagnostics"], json::array()) << diags.dump(2);
  // Now: line 9 is the task, 11 its `done when fuel.level <= 50 %`.

  // Hover on a key: the schema's documentation and unit.
  json hover = result_of(server.handle(request(2, "textDocument/hover", at(uri, 8, 5))), 2);
  const std::string text = hover["result"]["contents"]["value"].get<std::string>();
  const hudsim::dsl::Key* key = hudsim::dsl::kind_section(hudsim::dsl::Kind::Scenario).find("time_limit");
  ASSERT_NE(key, nullptr);
  EXPECT_NE(text.find(std::string(key->doc)), std::string::npos) << text;
  EXPECT_NE(text.find("- unit: s (time); also `ms`, `min`, `h`"), std::string::npos) << text;
  EXPECT_NE(text.find("- default: `0 s`"), std::string::npos) << text;
  EXPECT_EQ(hover["result"]["contents"]["kind"], "markdown");
  EXPECT_EQ(hover["result"]["range"], range(8, 2, 8, 12));

  // Hover on a signal: the sensor's unit and range from the machine's catalogue.
  hover = result_of(server.handle(request(3, "textDocument/hover", at(uri, 11, 16))), 3);
  const std::string signal = hover["result"]["contents"]["value"].get<std::string>();
  EXPECT_NE(signal.find("**`fuel.level`**: a sensor of the machine (tractor.machine:"), std::string::npos) << signal;
  EXPECT_NE(signal.find("- unit: % (dimensionless)"), std::string::npos) << signal;
  EXPECT_EQ(hover["result"]["range"], range(11, 14, 11, 24));

  // Completion of keys in the task's block: `done` is there already (once only), `show` may repeat.
  json completion = result_of(server.handle(request(4, "textDocument/completion", at(uri, 10, 4))), 4);
  std::vector<std::string> keys = labels(completion);
  EXPECT_TRUE(has(keys, "show") && has(keys, "hide") && has(keys, "when") && has(keys, "time_limit")) << completion.dump();
  EXPECT_FALSE(has(keys, "done"));
  EXPECT_FALSE(has(keys, "goal"));  // a key of the scenario block, not of a task

  // Completion of signal names after `when`, replacing the word typed so far ("fuel.le").
  completion = result_of(server.handle(request(5, "textDocument/completion", at(uri, 11, 21))), 5);
  const std::vector<std::string> signals = labels(completion);
  EXPECT_TRUE(has(signals, "fuel.level") && has(signals, "engine.speed") && has(signals, "task.time")) << completion.dump();
  for (const json& item : completion["result"]["items"]) {
    if (item["label"] == "fuel.level") {
      EXPECT_EQ(item["textEdit"]["range"], range(11, 14, 11, 21));
    }
  }

  // Completion of units after a number: the key's dimension (time_limit: a time) ...
  completion = result_of(server.handle(request(6, "textDocument/completion", at(uri, 8, 18))), 6);
  const std::vector<std::string> times = labels(completion);
  EXPECT_TRUE(has(times, "min") && has(times, "s") && has(times, "h")) << completion.dump();
  EXPECT_FALSE(has(times, "kg"));
  // ... and in a condition, the compared signal's (fuel.level: dimensionless, shown in %).
  completion = result_of(server.handle(request(7, "textDocument/completion", at(uri, 11, 32))), 7);
  const std::vector<std::string> fuel = labels(completion);
  EXPECT_TRUE(has(fuel, "%")) << completion.dump();
  EXPECT_FALSE(has(fuel, "m"));

  // shutdown, then exit: exit code 0; a request after shutdown is refused.
  EXPECT_TRUE(result_of(server.handle(request(8, "shutdown", nullptr)), 8)["result"].is_null());
  EXPECT_EQ(result_of(server.handle(request(9, "textDocument/hover", at(uri, 8, 5))), 9)["error"]["code"], -32600);
  EXPECT_TRUE(server.handle(notify("exit", nullptr)).empty());
  EXPECT_TRUE(server.exit_requested());
  EXPECT_EQ(server.exit_code(), 0);
}

TEST(LspServer, ImportedFilesAreLintedFromTheEditorAndReportedAtTheirUri) {
  Server server;
  initialize(server, editor_capabilities());
  // The shipped HUD, edited in the editor (not saved): a misspelt signal.
  std::string hud;
  {
    hudsim::dsl::Session s;
    ASSERT_TRUE(s.read_file(kContent + "/hud/default.hud", hud));
  }
  const size_t at_source = hud.find("source = fuel.level");
  ASSERT_NE(at_source, std::string::npos);
  std::string broken = hud;
  broken.replace(at_source, 19, "source = fuel.levl");
  const std::string hud_uri = content_uri("hud/default.hud");
  const std::string scenario_uri = content_uri("scenarios/lsp_import.scenario");
  send(server, open(hud_uri, broken));
  std::string scenario = kScenario;
  const std::string second = "  time_limit = 12 min\n";
  scenario.erase(scenario.find(second), second.size());
  const auto out = send(server, open(scenario_uri, scenario));
  // The scenario's own lint finds the HUD's error in the editor's text and sends it to the HUD's URI.
  json hud_diags = published(out, hud_uri);
  ASSERT_FALSE(hud_diags.is_null());
  ASSERT_EQ(hud_diags["diagnostics"].size(), 1u) << hud_diags.dump(2);  // the HUD's own lint and the scenario's agree: once
  EXPECT_EQ(hud_diags["diagnostics"][0]["code"], "E023");
  const std::string head = "gauge 'fuel' shows 'fuel.levl', which is not a sensor of ";
  EXPECT_EQ(hud_diags["diagnostics"][0]["message"].get<std::string>().substr(0, head.size()), head);
  json own = published(out, scenario_uri);
  ASSERT_FALSE(own.is_null());

  // Fixing the HUD in the editor relints the scenario too (it read the HUD): both are clean.
  const auto fixed = send(server, notify("textDocument/didChange", {{"textDocument", {{"uri", hud_uri}, {"version", 2}}},
                                                                    {"contentChanges", {{{"text", hud}}}}}));
  EXPECT_EQ(published(fixed, hud_uri)["diagnostics"], json::array());
  EXPECT_EQ(published(fixed, scenario_uri)["diagnostics"], json::array());

  // Broken again, then closed unsaved: the scenario reads the HUD from disk (clean), so the HUD's
  // diagnostics are withdrawn.
  const auto again = send(server, notify("textDocument/didChange", {{"textDocument", {{"uri", hud_uri}, {"version", 3}}},
                                                                    {"contentChanges", {{{"text", broken}}}}}));
  EXPECT_EQ(published(again, hud_uri)["diagnostics"].size(), 1u);
  const auto closed = send(server, notify("textDocument/didClose", {{"textDocument", {{"uri", hud_uri}}}}));
  ASSERT_FALSE(published(closed, hud_uri).is_null());
  EXPECT_EQ(published(closed, hud_uri)["diagnostics"], json::array());
  EXPECT_FALSE(published(closed, hud_uri).contains("version"));  // no longer open
  EXPECT_EQ(published(closed, scenario_uri)["diagnostics"], json::array());
}

TEST(LspServer, NegotiatesUtf8AndOtherwiseCountsUtf16) {
  // An unknown key after a string with two two-byte letters on the same line.
  const std::string text = "hudsim 1 scenario\nimport \"../machines/tractor.machine\"\nimport \"../hud/default.hud\"\n"
                           "scenario \"x\" {\n  goal = time > 10 s\n"
                           "  alarm hot when engine.speed > 2000 rpm { message = \"ÉTÉ\"  prority = info }\n}\n";
  const std::string uri = content_uri("scenarios/lsp_utf.scenario");
  auto column = [&](json capabilities, std::string& encoding) {
    Server server;
    encoding = initialize(server, capabilities)["result"]["capabilities"]["positionEncoding"];
    json diags = published(send(server, open(uri, text)), uri);
    for (const json& d : diags["diagnostics"])
      if (d["code"] == "E012") return d["range"]["start"]["character"].get<int>();
    ADD_FAILURE() << diags.dump(2);
    return -1;
  };
  std::string enc8, enc16;
  const int utf8 = column({{"general", {{"positionEncodings", {"utf-8", "utf-16"}}}}}, enc8);
  const int utf16 = column(json::object(), enc16);
  EXPECT_EQ(enc8, "utf-8");
  EXPECT_EQ(enc16, "utf-16");
  const std::string line = "  alarm hot when engine.speed > 2000 rpm { message = \"ÉTÉ\"  ";
  EXPECT_EQ(utf8, static_cast<int>(line.size()));
  EXPECT_EQ(utf16, utf8 - 2);
}

TEST(LspServer, AnswersBadMessagesWithJsonRpcErrorsAndKeepsGoing) {
  Server server;
  auto one = [&](const std::vector<json>& out) {
    EXPECT_EQ(out.size(), 1u);
    return out.empty() ? json() : out[0];
  };
  EXPECT_EQ(one(server.handle_text("{not json"))["error"]["code"], -32700);
  EXPECT_TRUE(one(server.handle_text("{not json"))["id"].is_null());
  EXPECT_EQ(one(server.handle_text("[1, 2]"))["error"]["code"], -32600);
  EXPECT_EQ(one(server.handle_text(R"({"jsonrpc": "2.0", "id": 1, "method": 7})"))["error"]["code"], -32600);
  EXPECT_EQ(one(server.handle(request(1, "textDocument/hover", at("file:///x.hud", 0, 0))))["error"]["code"], -32002);
  initialize(server, json::object());
  EXPECT_EQ(one(server.handle(request(2, "initialize", json::object())))["error"]["code"], -32600);
  json unknown = one(server.handle({{"jsonrpc", "2.0"}, {"id", "abc"}, {"method", "textDocument/rename"}}));
  EXPECT_EQ(unknown["error"]["code"], -32601);
  EXPECT_EQ(unknown["id"], "abc");
  EXPECT_TRUE(server.handle(notify("$/setTrace", {{"value", "off"}})).empty());
  EXPECT_TRUE(server.handle(notify("workspace/somethingNew", json::object())).empty());
  EXPECT_EQ(one(server.handle(request(3, "textDocument/hover", {{"textDocument", {{"uri", "file:///x.hud"}}}})))["error"]["code"],
            -32602);  // no position
  EXPECT_EQ(one(server.handle(request(4, "textDocument/hover", at("file:///not/open.hud", 0, 0))))["error"]["code"], -32602);
  json log = one(server.handle(notify("textDocument/didChange", {{"textDocument", {{"uri", "file:///not/open.hud"}}},
                                                                  {"contentChanges", json::array()}})));
  EXPECT_EQ(log["method"], "window/logMessage");
  EXPECT_EQ(log["params"]["type"], 1);
  EXPECT_TRUE(server.handle(notify("textDocument/didOpen", {{"textDocument", {{"uri", 5}}}})).size() == 1);  // logged

  // Hostile documents: invalid UTF-8 and NUL bytes, imports of a folder and of nothing. Diagnostics,
  // no crash, and every message still serialises as JSON.
  const std::string uri = content_uri("scenarios/lsp_bad.scenario");
  std::string bad = std::string("hudsim 1 scenario\nimport \"../hud\"\nimport \"../machines/none.machine\"\nscenario \"\xFF\xFE") +
                    '\0' + "\" {\n";
  const auto out = send(server, open(uri, bad));
  json diags = published(out, uri);
  ASSERT_FALSE(diags.is_null());
  std::vector<std::string> codes;
  for (const json& d : diags["diagnostics"]) codes.push_back(d["code"]);
  EXPECT_TRUE(has(codes, "E018")) << diags.dump(2, ' ', false, json::error_handler_t::replace);
  for (const json& m : out) EXPECT_NO_THROW(m.dump(-1, ' ', false, json::error_handler_t::replace));
  // Hover and completion anywhere in it answer (possibly with nothing).
  for (int line = 0; line < 6; ++line)
    for (int character = 0; character < 40; character += 3) {
      json h = one(server.handle(request(10, "textDocument/hover", at(uri, line, character))));
      EXPECT_TRUE(h.contains("result")) << h.dump(-1, ' ', false, json::error_handler_t::replace);
      json c = one(server.handle(request(11, "textDocument/completion", at(uri, line, character))));
      EXPECT_TRUE(c.contains("result"));
    }
  // exit without shutdown: exit code 1.
  server.handle(notify("exit", nullptr));
  EXPECT_TRUE(server.exit_requested());
  EXPECT_EQ(server.exit_code(), 1);
}

}  // namespace

namespace {

// The shipped scenario as it is, opened in the editor: values of a choice key, gauge names after
// `show`, units of the key's dimension replacing the unit typed so far; nothing in comments and strings.
TEST(LspServer, CompletesChoicesGaugesAndUnitsOnTheShippedScenario) {
  std::string text;
  {
    hudsim::dsl::Session s;
    ASSERT_TRUE(s.read_file(kContent + "/scenarios/default.scenario", text));
  }
  Server server;
  initialize(server, json::object());
  const std::string uri = content_uri("scenarios/default.scenario");
  json diags = published(send(server, open(uri, text)), uri);
  EXPECT_EQ(diags["diagnostics"], json::array()) << diags.dump(2);
  // The position of `word` in the first line holding `line_text` (ASCII lines: UTF-16 = bytes).
  auto where = [&](const std::string& line_text, const std::string& word, int& line, int& character) {
    line = 0;
    for (size_t start = 0; start < text.size(); ++line) {
      const size_t end = text.find('\n', start);
      const std::string l = text.substr(start, end - start);
      if (l.find(line_text) != std::string::npos) {
        character = static_cast<int>(l.find(word));
        return;
      }
      start = end + 1;
    }
    ADD_FAILURE() << "no line with " << line_text;
  };
  int line = 0, character = 0;
  where("priority = warning", "warning", line, character);
  EXPECT_EQ(labels(result_of(server.handle(request(2, "textDocument/completion", at(uri, line, character))), 2)),
            (std::vector<std::string>{"info", "warning", "danger"}));
  where("show tach, lift, tilt", "lift", line, character);
  const std::vector<std::string> gauges = labels(result_of(server.handle(request(3, "textDocument/completion", at(uri, line, character))), 3));
  EXPECT_TRUE(has(gauges, "tach") && has(gauges, "lift") && has(gauges, "load")) << ::testing::PrintToString(gauges);
  // "10 m|in": the "m" typed so far is replaced by a unit of time.
  where("time_limit = 10 min", "min", line, character);
  json units = result_of(server.handle(request(4, "textDocument/completion", at(uri, line, character + 1))), 4);
  EXPECT_TRUE(has(labels(units), "min") && !has(labels(units), "kg")) << units.dump();
  for (const json& item : units["result"]["items"]) {
    EXPECT_EQ(item["textEdit"]["range"], range(line, character, line, character + 1));
  }
  // Go to definition: a signal to its sensor, a gauge to the HUD, a named condition to its entry.
  where("metric fuel {", "fuel.level", line, character);
  json target = result_of(server.handle(request(7, "textDocument/definition", at(uri, line, character + 2))), 7)["result"];
  EXPECT_EQ(target["uri"], content_uri("machines/tractor.machine")) << target.dump();
  where("show tach, lift, tilt", "lift", line, character);
  target = result_of(server.handle(request(8, "textDocument/definition", at(uri, line, character))), 8)["result"];
  EXPECT_EQ(target["uri"], content_uri("hud/default.hud")) << target.dump();
  int condition_line = 0;
  where("condition at_marks =", "at_marks", condition_line, character);
  const int name_at = character;
  where("when at_marks {", "at_marks", line, character);
  target = result_of(server.handle(request(9, "textDocument/definition", at(uri, line, character))), 9)["result"];
  EXPECT_EQ(target["uri"], uri);
  EXPECT_EQ(target["range"], range(condition_line, name_at, condition_line, name_at + 8));
  // Nothing inside a comment or a string.
  where("// The score", "score", line, character);
  EXPECT_TRUE(labels(result_of(server.handle(request(5, "textDocument/completion", at(uri, line, character))), 5)).empty());
  where("message = \"OUT OF FUEL\"", "FUEL", line, character);
  EXPECT_TRUE(labels(result_of(server.handle(request(6, "textDocument/completion", at(uri, line, character))), 6)).empty());
}

// The builders' checks (tools/content_check.h, as hudlint runs them) reach the editor when a
// document is opened or saved; while typing, only the language's checks run (a machine is
// assembled for them: ~80 ms). An impossible inertia is E041 at its key.
TEST(LspServer, BuildersChecksOnOpenAndSave) {
  Server server(hudsim::tools::content_checks());
  initialize(server, editor_capabilities());
  const std::string text = "hudsim 1 machine\nmachine \"m\" {\n  mechanism {\n"
                           "    body a { mass = 1 kg  inertia = (1, 1, 5) kg m^2 }\n"
                           "    joint j revolute { parent = ground  child = a }\n  }\n}\n";
  const std::string uri = content_uri("mechanisms/lsp_inertia.machine");
  const auto codes = [&](const json& diags) {
    std::vector<std::string> out;
    for (const json& d : diags["diagnostics"]) out.push_back(d["code"].get<std::string>());
    return out;
  };
  json diags = published(send(server, open(uri, text)), uri);
  ASSERT_FALSE(diags.is_null());
  EXPECT_TRUE(has(codes(diags), "E041")) << diags.dump(2);
  // A change (a comment added at the end): the language's checks alone.
  json change = notify("textDocument/didChange",
                       {{"textDocument", {{"uri", uri}, {"version", 2}}},
                        {"contentChanges", {{{"range", range(7, 0, 7, 0)}, {"text", "// edited\n"}}}}});
  diags = published(send(server, change), uri);
  ASSERT_FALSE(diags.is_null());
  EXPECT_FALSE(has(codes(diags), "E041")) << diags.dump(2);
  // Saved: the builders' checks again.
  diags = published(send(server, notify("textDocument/didSave", {{"textDocument", {{"uri", uri}}}})), uri);
  ASSERT_FALSE(diags.is_null());
  EXPECT_TRUE(has(codes(diags), "E041")) << diags.dump(2);
}

}  // namespace
