#include "tools/report/report_json.h"

#include <cmath>
#include <fmt/format.h>

#include "dsl/dsl_utf8.h"

namespace hudsim::report {

// One UTF-8 check for the language and the reports (dsl/dsl_utf8.h).
std::string valid_utf8(std::string_view s) { return dsl::valid_utf8(s); }

std::string json_string(std::string_view raw) { return '"' + dsl::json_escape(raw) + '"'; }

void JsonWriter::newline() {
  out_ += '\n';
  out_.append(2 * counts_.size(), ' ');
}

void JsonWriter::before_value() {
  if (after_key_) {
    after_key_ = false;
    return;
  }
  if (!counts_.empty()) {
    if (counts_.back()++ > 0) out_ += ',';
    newline();
  }
}

JsonWriter& JsonWriter::begin_object() {
  before_value();
  out_ += '{';
  counts_.push_back(0);
  kinds_.push_back('{');
  return *this;
}

JsonWriter& JsonWriter::begin_array() {
  before_value();
  out_ += '[';
  counts_.push_back(0);
  kinds_.push_back('[');
  return *this;
}

JsonWriter& JsonWriter::end_object() {
  const bool empty = counts_.back() == 0;
  counts_.pop_back();
  kinds_.pop_back();
  if (!empty) newline();
  out_ += '}';
  if (counts_.empty()) out_ += '\n';
  return *this;
}

JsonWriter& JsonWriter::end_array() {
  const bool empty = counts_.back() == 0;
  counts_.pop_back();
  kinds_.pop_back();
  if (!empty) newline();
  out_ += ']';
  if (counts_.empty()) out_ += '\n';
  return *this;
}

JsonWriter& JsonWriter::key(std::string_view k) {
  before_value();
  out_ += json_string(k);
  out_ += ": ";
  after_key_ = true;
  return *this;
}

JsonWriter& JsonWriter::value(double v) {
  if (!std::isfinite(v)) return null();
  before_value();
  // Shortest round-trip form; JSON has no "-0" issue (it is valid) and no exponent-only forms.
  std::string s = fmt::format("{}", v);
  if (s == "inf" || s == "-inf" || s == "nan") s = "null";
  out_ += s;
  return *this;
}

JsonWriter& JsonWriter::value(std::int64_t v) {
  before_value();
  out_ += fmt::format("{}", v);
  return *this;
}

JsonWriter& JsonWriter::value(std::uint64_t v) {
  before_value();
  out_ += fmt::format("{}", v);
  return *this;
}

JsonWriter& JsonWriter::value(bool v) {
  before_value();
  out_ += v ? "true" : "false";
  return *this;
}

JsonWriter& JsonWriter::value(std::string_view v) {
  before_value();
  out_ += json_string(v);
  return *this;
}

JsonWriter& JsonWriter::null() {
  before_value();
  out_ += "null";
  return *this;
}

}  // namespace hudsim::report
