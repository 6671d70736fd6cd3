// A small JSON writer: pretty-printed (two spaces), keys in the order written, strings escaped as
// RFC 8259 requires (control characters as \uXXXX), invalid UTF-8 replaced by U+FFFD, numbers in
// their shortest round-trip form, non-finite numbers as null. The output is always valid JSON when
// begin/end calls pair up.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace hudsim::report {

// `s` as a JSON string literal, quotes included.
std::string json_string(std::string_view s);
// `s` with invalid UTF-8 sequences replaced by U+FFFD.
std::string valid_utf8(std::string_view s);

class JsonWriter {
 public:
  JsonWriter& begin_object();
  JsonWriter& end_object();
  JsonWriter& begin_array();
  JsonWriter& end_array();
  JsonWriter& key(std::string_view k);  // inside an object, before each value
  JsonWriter& value(double v);           // non-finite: null
  JsonWriter& value(std::int64_t v);
  JsonWriter& value(int v) { return value(static_cast<std::int64_t>(v)); }
  JsonWriter& value(std::uint64_t v);
  JsonWriter& value(bool v);
  JsonWriter& value(std::string_view v);
  JsonWriter& value(const char* v) { return value(std::string_view(v)); }
  JsonWriter& value(const std::string& v) { return value(std::string_view(v)); }
  JsonWriter& null();
  // An empty string as null, else the string.
  JsonWriter& string_or_null(std::string_view v) { return v.empty() ? null() : value(v); }
  template <class T>
  JsonWriter& field(std::string_view k, const T& v) {
    key(k);
    return value(v);
  }
  const std::string& text() const { return out_; }

 private:
  void before_value();
  void newline();
  std::string out_;
  std::vector<int> counts_;  // values written in each open container
  std::vector<char> kinds_;  // '{' or '['
  bool after_key_ = false;
};

}  // namespace hudsim::report
