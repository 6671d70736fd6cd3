// Hand-written lexer and recursive-descent parser (see dsl_syntax.h for the grammar).
#include <fmt/format.h>

#include <array>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <deque>
#include <iterator>
#include <vector>

#include "dsl/dsl_syntax.h"
#include "dsl/dsl_utf8.h"

namespace hudsim::dsl {

const char* expr_kind_name(ExprKind k) {
  switch (k) {
    case ExprKind::Number: return "number";
    case ExprKind::String: return "string";
    case ExprKind::Colour: return "colour";
    case ExprKind::Bool: return "boolean";
    case ExprKind::Name: return "name";
    case ExprKind::Call: return "function call";
    case ExprKind::Tuple: return "tuple";
    case ExprKind::List: return "list";
    case ExprKind::Range: return "range";
    case ExprKind::Neg: return "negation";
    case ExprKind::Compare: return "comparison";
    case ExprKind::In: return "range test";
    case ExprKind::Not: return "condition";
    case ExprKind::And: return "condition";
    case ExprKind::Or: return "condition";
    case ExprKind::For: return "condition";
    case ExprKind::Deadband: return "condition";
    case ExprKind::Latch: return "condition";
    case ExprKind::Inside: return "condition";
    case ExprKind::Distance: return "distance";
  }
  return "value";
}

const char* cmp_op_text(CmpOp op) {
  switch (op) {
    case CmpOp::Lt: return "<";
    case CmpOp::Le: return "<=";
    case CmpOp::Gt: return ">";
    case CmpOp::Ge: return ">=";
    case CmpOp::Eq: return "==";
    case CmpOp::Ne: return "!=";
  }
  return "?";
}

const std::vector<std::string_view>& content_kinds() {
  static const std::vector<std::string_view> kinds = {"machine", "world", "hud", "scenario", "batch", "controls"};
  return kinds;
}

namespace {

constexpr int kMaxDepth = kMaxNesting;

enum class Tok {
  Ident, Number, String, Colour,
  LBrace, RBrace, LParen, RParen, LBracket, RBracket,
  Comma, Semicolon, Equals, Colon, DotDot,
  Lt, Le, Gt, Ge, EqEq, Ne, Minus, Star, Slash, Caret, Percent,
  End,
};

const char* tok_name(Tok t) {
  switch (t) {
    case Tok::Ident: return "a name";
    case Tok::Number: return "a number";
    case Tok::String: return "a string";
    case Tok::Colour: return "a colour";
    case Tok::LBrace: return "'{'";
    case Tok::RBrace: return "'}'";
    case Tok::LParen: return "'('";
    case Tok::RParen: return "')'";
    case Tok::LBracket: return "'['";
    case Tok::RBracket: return "']'";
    case Tok::Comma: return "','";
    case Tok::Semicolon: return "';'";
    case Tok::Equals: return "'='";
    case Tok::Colon: return "':'";
    case Tok::DotDot: return "'..'";
    case Tok::Lt: return "'<'";
    case Tok::Le: return "'<='";
    case Tok::Gt: return "'>'";
    case Tok::Ge: return "'>='";
    case Tok::EqEq: return "'=='";
    case Tok::Ne: return "'!='";
    case Tok::Minus: return "'-'";
    case Tok::Star: return "'*'";
    case Tok::Slash: return "'/'";
    case Tok::Caret: return "'^'";
    case Tok::Percent: return "'%'";
    case Tok::End: return "the end of the file";
  }
  return "?";
}

// Tokens are small and hold no memory of their own: names and numbers are views of the source
// text, and a string's content is a view of the source unless it had to be unescaped (then of the
// lexer's side store, which lives as long as the lexer).
struct Token {
  Tok kind = Tok::End;
  bool newline_before = false;  // a line break separates this token from the previous one
  int32_t braces = 0;           // '{' minus '}' before this token (error recovery counts blocks with it)
  uint32_t begin = 0, end = 0;
  double number = 0.0;
  std::string_view text;  // identifier, number as written, string content (unescaped)
};

// ASCII character classes (the C locale's, which <cctype> would look up per call).
enum : uint8_t { kAlpha = 1, kDigit = 2, kHex = 4 };
constexpr std::array<uint8_t, 256> kCharClass = [] {
  std::array<uint8_t, 256> t{};
  for (int c = 'a'; c <= 'z'; ++c) t[c] |= kAlpha;
  for (int c = 'A'; c <= 'Z'; ++c) t[c] |= kAlpha;
  for (int c = '0'; c <= '9'; ++c) t[c] |= kDigit | kHex;
  for (int c = 'a'; c <= 'f'; ++c) t[c] |= kHex;
  for (int c = 'A'; c <= 'F'; ++c) t[c] |= kHex;
  return t;
}();
bool is_alpha(char c) { return (kCharClass[static_cast<unsigned char>(c)] & kAlpha) != 0; }
bool is_digit(char c) { return (kCharClass[static_cast<unsigned char>(c)] & kDigit) != 0; }
bool ident_start(char c) { return is_alpha(c) || c == '_'; }
bool ident_char(char c) { return (kCharClass[static_cast<unsigned char>(c)] & (kAlpha | kDigit)) != 0 || c == '_'; }
bool is_hex(char c) { return (kCharClass[static_cast<unsigned char>(c)] & kHex) != 0; }

// The value of a number token's text, as strtod reads it; false when strtod would not read all of
// it or the value is not finite. Plain digits and std::from_chars (both exact, as strtod is) spare
// the copy strtod needs for its terminating NUL; anything they do not take goes to strtod.
bool number_value(std::string_view num, double& v) {
  if (num.size() <= 15) {  // below 10^15 every integer is a double
    uint64_t whole = 0;
    size_t k = 0;
    while (k < num.size() && is_digit(num[k])) whole = whole * 10 + static_cast<uint64_t>(num[k++] - '0');
    if (k == num.size() && k > 0) {
      v = static_cast<double>(whole);
      return true;
    }
  }
  const auto [end, ec] = std::from_chars(num.data(), num.data() + num.size(), v);
  if (ec == std::errc{} && end == num.data() + num.size() && std::isfinite(v)) return true;
  const std::string copy(num);
  char* endp = nullptr;
  v = std::strtod(copy.c_str(), &endp);
  return endp == copy.c_str() + copy.size() && std::isfinite(v);
}

// Produces the tokens of one file, one at a time. The lexer runs twice over a file: first alone,
// to report its errors (all of them come before the parser's, and they count against the file's
// budget, which the parser must know from its start), then quietly, feeding the parser, so that
// the tokens of a large file never all exist at once.
class Lexer {
 public:
  // `diags` null: quiet (the errors are counted, as they decide where the tokens stop, not reported).
  Lexer(const SourceFile& f, int source, Diagnostics* diags) : text_(f.text), source_(source), diags_(diags) {
    i_ = text_.starts_with(kUtf8Bom) ? kUtf8Bom.size() : 0;  // a byte-order mark is accepted
  }

  // The next token; after the end of the file, the End token again.
  // (Written into the caller's slot field by field: a token built here and copied out was read
  // back whole while its field stores were still in flight, a store-forwarding stall on every
  // token, more than half of the lexer's samples.)
  void next(Token& t) {
    if (ended_) {
      t = end_;
      return;
    }
    scan(t);
    t.braces = braces_;
    if (t.kind == Tok::LBrace) ++braces_;
    if (t.kind == Tok::RBrace) --braces_;
    if (t.kind == Tok::End) {
      ended_ = true;
      end_ = t;
    }
  }

  // Reads the rest of the file (its errors counted, or reported when the lexer has diagnostics).
  void skip_to_end() {
    Token t;
    do next(t);
    while (t.kind != Tok::End);
  }

  int errors() const { return errors_; }
  bool stopped() const { return stopped_; }

 private:
  void scan(Token& t) {
    const size_t n = text_.size();
    size_t& i = i_;
    while (true) {
      if (stopped_) {  // the file's error budget is spent: the tokens end here
        t = Token{};
        t.begin = t.end = static_cast<uint32_t>(i);
        return;
      }
      // Whitespace and comments.
      while (i < n) {
        char c = text_[i];
        if (c == '\n') { newline_ = true; ++i; }
        else if (c == ' ' || c == '\t' || c == '\r') ++i;
        else if (c == '/' && i + 1 < n && text_[i + 1] == '/') {
          const size_t eol = text_.find('\n', i);
          i = eol == std::string_view::npos ? n : eol;
        }
        else break;
      }
      t = Token{};
      t.newline_before = newline_;
      newline_ = false;
      t.begin = static_cast<uint32_t>(i);
      if (errors_ >= kMaxErrorsPerFile) i = n;  // a binary file: stop at the error budget, as the parser does
      if (i >= n) {
        t.kind = Tok::End;
        t.end = t.begin;
        return;
      }
      char c = text_[i];
      if (c == '\xc2' && text_.compare(i, 3, "\xc2\xb0" "C") == 0 && !(i + 3 < n && ident_char(text_[i + 3]))) {
        t.kind = Tok::Ident;  // the unit °C (degC)
        t.text = text_.substr(i, 3);
        i += 3;
      } else if (ident_start(c)) {
        size_t s = i;
        while (i < n) {
          if (ident_char(text_[i])) ++i;
          else if (text_[i] == '.' && i + 1 < n && ident_start(text_[i + 1])) ++i;
          else break;
        }
        t.kind = Tok::Ident;
        t.text = text_.substr(s, i - s);
      } else if (is_digit(c) || (c == '.' && i + 1 < n && is_digit(text_[i + 1]))) {
        size_t s = i;
        while (i < n && is_digit(text_[i])) ++i;
        if (i < n && text_[i] == '.' && !(i + 1 < n && text_[i + 1] == '.')) {
          ++i;
          while (i < n && is_digit(text_[i])) ++i;
        }
        bool bad = false;
        if (i < n && (text_[i] == 'e' || text_[i] == 'E') && i + 1 < n &&
            (is_digit(text_[i + 1]) ||
             ((text_[i + 1] == '+' || text_[i + 1] == '-') && i + 2 < n && is_digit(text_[i + 2])))) {
          i += 2;
          while (i < n && is_digit(text_[i])) ++i;
        }
        // A second decimal point (1.2.3) is malformed.
        if (i < n && text_[i] == '.' && i + 1 < n && is_digit(text_[i + 1])) {
          bad = true;
          while (i < n && (is_digit(text_[i]) || text_[i] == '.')) ++i;
        }
        const std::string_view num = text_.substr(s, i - s);
        double v = 0.0;
        t.end = static_cast<uint32_t>(i);
        if (!number_value(num, v) || bad) {
          error("E007", t.begin, t.end, fmt::format("malformed number '{}'", num));
          v = 0.0;
        }
        t.kind = Tok::Number;
        t.number = v;
        t.text = num;
      } else if (c == '"') {
        ++i;
        t.kind = Tok::String;
        // Most strings are printable ASCII without escapes: their content is the source text.
        size_t e = i;
        while (e < n && static_cast<unsigned char>(text_[e]) >= 0x20 && static_cast<unsigned char>(text_[e]) < 0x7f &&
               text_[e] != '"' && text_[e] != '\\')
          ++e;
        if (e < n && text_[e] == '"') {
          t.text = text_.substr(i, e - i);
          i = e + 1;
        } else {
          t.text = unescape_string(t.begin);
        }
      } else if (c == '#') {
        size_t s = i++;
        while (i < n && ident_char(text_[i])) ++i;
        std::string_view body = text_.substr(s + 1, i - s - 1);
        bool ok = body.size() == 6;
        for (char d : body) ok = ok && is_hex(d);
        t.end = static_cast<uint32_t>(i);
        if (!ok) {
          error("E008", t.begin, t.end, fmt::format("malformed colour '{}'", text_.substr(s, i - s)))
              .help("write colours as #rrggbb with six hexadecimal digits, e.g. #40ff80, or by name (red, green, ...)");
        }
        t.kind = Tok::Colour;
        t.number = ok ? static_cast<double>(std::strtol(std::string(body).c_str(), nullptr, 16)) : 0.0;
      } else {
        auto two = [&](char a, char b) { return c == a && i + 1 < n && text_[i + 1] == b; };
        int len = 1;
        if (two('.', '.')) { t.kind = Tok::DotDot; len = 2; }
        else if (two('<', '=')) { t.kind = Tok::Le; len = 2; }
        else if (two('>', '=')) { t.kind = Tok::Ge; len = 2; }
        else if (two('=', '=')) { t.kind = Tok::EqEq; len = 2; }
        else if (two('!', '=')) { t.kind = Tok::Ne; len = 2; }
        else {
          switch (c) {
            case '{': t.kind = Tok::LBrace; break;
            case '}': t.kind = Tok::RBrace; break;
            case '(': t.kind = Tok::LParen; break;
            case ')': t.kind = Tok::RParen; break;
            case '[': t.kind = Tok::LBracket; break;
            case ']': t.kind = Tok::RBracket; break;
            case ',': t.kind = Tok::Comma; break;
            case ';': t.kind = Tok::Semicolon; break;
            case '=': t.kind = Tok::Equals; break;
            case ':': t.kind = Tok::Colon; break;
            case '<': t.kind = Tok::Lt; break;
            case '>': t.kind = Tok::Gt; break;
            case '-': t.kind = Tok::Minus; break;
            case '*': t.kind = Tok::Star; break;
            case '/': t.kind = Tok::Slash; break;
            case '^': t.kind = Tok::Caret; break;
            case '%': t.kind = Tok::Percent; break;
            default: {
              unexpected(i);
              newline_ = t.newline_before;
              continue;
            }
          }
        }
        i += static_cast<size_t>(len);
      }
      t.end = static_cast<uint32_t>(i);
      return;
    }
  }

  // A string with escapes or with bytes other than printable ASCII, from its opening quote at
  // `begin`: reports what strings may not hold, moves i_ past it and returns its unescaped content
  // (kept in the side store).
  std::string_view unescape_string(uint32_t begin) {
    const size_t n = text_.size();
    size_t& i = i_;
    std::string value;
    bool closed = false;
    while (i < n && text_[i] != '\n' && errors_ < kMaxErrorsPerFile) {
      char d = text_[i];
      if (d == '"') { closed = true; ++i; break; }
      if (d == '\\' && i + 1 < n && text_[i + 1] != '\n') {
        char e = text_[i + 1];
        if (e == 'n') value += '\n';
        else if (e == 't') value += '\t';
        else if (e == '"' || e == '\\') value += e;
        else {
          std::uint32_t cp = 0;
          const size_t len = std::max<size_t>(utf8_sequence(text_, i + 1, cp), 1);
          const bool printable = len > 1 || (static_cast<unsigned char>(e) >= 0x20 && e != 0x7f);
          error("E006", static_cast<uint32_t>(i), static_cast<uint32_t>(i + 1 + len),
                printable ? fmt::format("unknown escape '\\{}' in string", valid_utf8(text_.substr(i + 1, len)))
                          : fmt::format("unknown escape: '\\' before byte 0x{:02x} in string", static_cast<unsigned char>(e)))
              .help("the escapes are \\\", \\\\, \\n and \\t");
          value += valid_utf8(text_.substr(i + 1, len));
          i += 1 + len;
          continue;
        }
        i += 2;
        continue;
      }
      // Strings hold printable UTF-8 text: a NUL, another control character or a byte that is
      // not UTF-8 would reach the HUD's text, file names and JSON output. Printable ASCII runs
      // are taken whole (most strings are nothing else).
      {
        size_t e = i;
        while (e < n && static_cast<unsigned char>(text_[e]) >= 0x20 && static_cast<unsigned char>(text_[e]) < 0x7f &&
               text_[e] != '"' && text_[e] != '\\')
          ++e;
        if (e > i) {
          value.append(text_.substr(i, e - i));
          i = e;
          continue;
        }
      }
      std::uint32_t cp = 0;
      const size_t len = utf8_sequence(text_, i, cp);
      if (len == 0) {
        size_t e = i + 1;
        while (e < n && e < i + 4 && (static_cast<unsigned char>(text_[e]) & 0xC0) == 0x80) ++e;
        error("E055", static_cast<uint32_t>(i), static_cast<uint32_t>(e),
              fmt::format("invalid UTF-8 in string (byte 0x{:02x})", static_cast<unsigned char>(d)))
            .help("save the file as UTF-8");
        value += "\xef\xbf\xbd";
        i = e;
        continue;
      }
      if (cp == '\r' && i + 1 < n && text_[i + 1] == '\n') break;  // the end of a CRLF line: unterminated
      if ((cp < 0x20 && cp != '\t') || cp == 0x7f) {
        error("E055", static_cast<uint32_t>(i), static_cast<uint32_t>(i + 1),
              cp == 0 ? std::string("NUL byte in string")
                      : fmt::format("control character U+{:04X} in string", cp))
            .help("strings hold printable text; write a line break as \\n and a tab as \\t");
        value += "\xef\xbf\xbd";
        ++i;
        continue;
      }
      value.append(text_.substr(i, len));
      i += len;
    }
    if (!closed && errors_ < kMaxErrorsPerFile) {
      error("E006", begin, static_cast<uint32_t>(i), "unterminated string")
          .help("close the string with '\"' on the same line");
    }
    return strings_.emplace_back(std::move(value));
  }
  // Reports the run of unexpected bytes at text_[i] as one diagnostic and moves i past it: one
  // character, or a run of control bytes and non-ASCII characters (binary data, a pasted symbol).
  void unexpected(size_t& i) {
    const size_t n = text_.size(), s = i;
    auto stray = [&](size_t k) {
      const auto u = static_cast<unsigned char>(text_[k]);
      return (u < 0x20 && u != '\t' && u != '\n' && u != '\r') || u >= 0x7f;
    };
    auto lead = [&](size_t k) { return (static_cast<unsigned char>(text_[k]) & 0xC0) != 0x80; };
    ++i;
    if (stray(s))
      while (i < n && stray(i) && text_.compare(i, 3, "\xc2\xb0" "C") != 0) ++i;
    size_t chars = 0;
    bool binary = false;
    for (size_t k = s; k < i; ++k) {
      chars += lead(k) ? 1 : 0;
      binary = binary || static_cast<unsigned char>(text_[k]) < 0x80;
    }
    if (chars <= 1) {  // one character: named (a UTF-8 sequence counts as one; a byte that starts
      // none, with the continuation bytes after it, as one)
      i = s;
      std::uint32_t cp = 0;
      const size_t len = utf8_sequence(text_, i, cp);
      if (len > 0) {
        i += len;
      } else {
        ++i;
        while (i < n && i < s + 4 && (static_cast<unsigned char>(text_[i]) & 0xC0) == 0x80) ++i;
      }
      const unsigned char uc = static_cast<unsigned char>(text_[s]);
      const std::string shown = len == 0                     ? fmt::format("byte 0x{:02x} (not UTF-8)", uc)
                                : cp == 0xfeff               ? std::string("U+FEFF (a byte-order mark inside the file)")
                                : (uc >= 0x20 && uc < 0x7f) ? fmt::format("'{}'", text_[s])
                                : cp >= 0x80                 ? fmt::format("'{}' (U+{:04X})", text_.substr(s, len), cp)
                                                             : fmt::format("byte 0x{:02x}", uc);
      Diagnostic& d = error("E005", static_cast<uint32_t>(s), static_cast<uint32_t>(i), "unexpected character " + shown);
      if (cp == 0xfeff && len > 0) d.help("a byte-order mark is accepted only at the very start of a file: delete this one");
      return;
    }
    const std::string run(text_.substr(s, i - s));
    const bool not_utf8 = valid_utf8(run) != run;  // shown as bytes too
    std::string shown;
    if (!binary && !not_utf8) {
      size_t cut = s;  // at most 16 characters shown
      for (size_t c = 0; cut < i && (c < 16 || !lead(cut)); ++cut) c += lead(cut) ? 1 : 0;
      shown = fmt::format("characters '{}{}' ({} characters)", text_.substr(s, cut - s), cut < i ? "..." : "", chars);
    } else {
      for (size_t k = s; k < i && k < s + 8; ++k) shown += fmt::format(" 0x{:02x}", static_cast<unsigned char>(text_[k]));
      shown = fmt::format("bytes{}{} ({} bytes{})", shown, i - s > 8 ? " ..." : "", i - s,
                          binary ? "; a binary file?" : ", not UTF-8");
    }
    error("E005", static_cast<uint32_t>(s), static_cast<uint32_t>(i), "unexpected " + shown);
  }
  // Every error of the lexer counts against the file's budget, which it shares with the parser.
  // A quiet lexer counts the error and fills a scratch diagnostic nobody reads.
  Diagnostic& error(const char* code, uint32_t b, uint32_t e, std::string msg) {
    Diagnostic& d = diags_ ? diags_->error(code, SourceRange{source_, b, e}, std::move(msg)) : (scratch_ = Diagnostic{});
    if (++errors_ >= kMaxErrorsPerFile && !stopped_) {
      d.note("too many errors in this file; stopping here");
      stopped_ = true;
    }
    return d;
  }
  std::string_view text_;
  int source_;
  Diagnostics* diags_;
  Diagnostic scratch_;
  std::deque<std::string> strings_;  // unescaped string contents (stable: tokens view them)
  size_t i_ = 0;                     // the next byte to read
  bool newline_ = true;              // a line break since the last token (the first token starts a line)
  int32_t braces_ = 0;
  bool ended_ = false;
  Token end_;                        // the End token, once reached
  int errors_ = 0;
  bool stopped_ = false;
};

struct ParseAbort {};  // thrown internally when the error budget of one file is exhausted

class Parser {
 public:
  // `errors`: the lexer's errors in this file, which count against the same budget.
  Parser(Lexer& lexer, int source, Diagnostics& diags, int errors = 0)
      : lexer_(lexer), source_(source), diags_(diags), errors_(errors) {
    lexer_.next(ring_[0]);
    lexer_.next(ring_[1]);
  }

  File parse_file(std::string_view file_text) {
    File file;
    file.source = source_;
    try {
      parse_header(file, file_text);
      while (!at(Tok::End)) {
        size_t before = pos_;
        if (at(Tok::RBrace)) {
          error("E009", cur_range(), "unexpected '}' at the top level").help("this '}' closes no block");
          advance();
          continue;
        }
        parse_entry_or_recover(file.entries, 0);
        if (pos_ == before) advance();
      }
    } catch (const ParseAbort&) {
      file.aborted = true;
    }
    return file;
  }

  bool parse_lone_expr(Expr& out) {
    try {
      out = parse_expr(0);
      if (!at(Tok::End)) {
        error("E009", cur_range(), fmt::format("expected the end of the value, got {}", describe(cur())));
        return false;
      }
      return true;
    } catch (const ParseAbort&) {
      return false;
    } catch (const SyntaxError&) {
      return false;
    }
  }

 private:
  // ---- tokens
  // The parser looks one token back and one ahead: the lexer keeps the ring filled to pos_ + 1.
  const Token& cur() const { return ring_[pos_ % kRing]; }
  const Token& peek() const { return ring_[(pos_ + 1) % kRing]; }
  void advance() {
    ++pos_;
    lexer_.next(ring_[(pos_ + 1) % kRing]);
  }
  bool at(Tok k) const { return cur().kind == k; }
  bool at_ident(std::string_view word) const { return at(Tok::Ident) && cur().text == word; }
  SourceRange range_of(const Token& t) const { return {source_, t.begin, t.end}; }
  SourceRange cur_range() const { return range_of(cur()); }
  SourceRange prev_range() const { return range_of(ring_[(pos_ > 0 ? pos_ - 1 : 0) % kRing]); }
  std::string describe(const Token& t) const {
    switch (t.kind) {
      case Tok::Ident: return fmt::format("'{}'", t.text);
      case Tok::Number: return fmt::format("the number {}", t.text);
      case Tok::String: return "a string";
      case Tok::Colour: return "a colour";
      default: return tok_name(t.kind);
    }
  }
  Diagnostic& error(const char* code, SourceRange r, std::string msg) {
    if (errors_ >= kMaxErrorsPerFile) throw ParseAbort{};  // the lexer spent the budget (and said so)
    Diagnostic& d = diags_.error(code, r, std::move(msg));
    if (++errors_ >= kMaxErrorsPerFile) {
      d.note("too many errors in this file; stopping here");
      throw ParseAbort{};
    }
    return d;
  }
  void expect(Tok k, std::string_view context) {
    if (at(k)) {
      advance();
      return;
    }
    error("E009", cur_range(), fmt::format("expected {} {}, got {}", tok_name(k), context, describe(cur())));
    throw SyntaxError{};
  }
  struct SyntaxError {};  // unwinds one entry; the entry loop recovers at the next line

  static bool is_keyword(std::string_view w) {
    return w == "when" || w == "for" || w == "and" || w == "or" || w == "not" || w == "in" ||
           w == "deadband" || w == "enter" || w == "leave";
  }

  // ---- header
  void parse_header(File& file, std::string_view text) {
    const Token t = cur();
    const uint32_t start = text.starts_with(kUtf8Bom) ? static_cast<uint32_t>(kUtf8Bom.size()) : 0;
    SourceRange line{source_, start, start};
    {
      uint32_t e = start;
      while (e < text.size() && text[e] != '\n' && text[e] != '\r') ++e;
      line.end = e;
    }
    file.header_range = line;
    if (!(t.kind == Tok::Ident && t.text == "hudsim") || t.begin != start || text.size() == start) {
      error("E002", t.kind == Tok::End ? line : cur_range(),
            "the first line must declare the language version and the content kind")
          .help("start the file with e.g. `hudsim 1 scenario` (kinds: machine, world, hud, scenario, batch)");
      // Without a header the first line is content: parse everything for as many errors as possible.
      return;
    }
    advance();
    if (!at(Tok::Number) || cur().newline_before) {
      error("E002", at(Tok::End) || cur().newline_before ? prev_range() : cur_range(),
            "expected the language version after 'hudsim'")
          .help(fmt::format("write `hudsim {} <kind>`", kLanguageVersion));
      while (!at(Tok::End) && !cur().newline_before) advance();
      return;
    }
    const Token v = cur();
    advance();
    if (v.number != std::floor(v.number) || v.text.find_first_of(".eE") != std::string::npos) {
      error("E002", range_of(v), fmt::format("the language version must be a whole number, got {}", v.text));
      while (!at(Tok::End) && !cur().newline_before) advance();
      return;
    }
    file.version = static_cast<int>(std::min(v.number, 1e6));
    bool version_ok = file.version == kLanguageVersion;
    if (!version_ok) {
      error("E003", range_of(v), fmt::format("unsupported language version {}", v.text))
          .note(fmt::format("this build of hudsim reads version {}", kLanguageVersion));
    }
    if (!at(Tok::Ident) || cur().newline_before) {
      error("E002", at(Tok::End) || cur().newline_before ? range_of(v) : cur_range(),
            "expected the content kind after the version")
          .help("the kinds are: machine, world, hud, scenario, batch");
      while (!at(Tok::End) && !cur().newline_before) advance();
      return;
    }
    const Token k = cur();
    advance();
    bool kind_ok = false;
    for (auto kind : content_kinds()) kind_ok = kind_ok || kind == k.text;
    if (!kind_ok) {
      Diagnostic& d = error("E004", range_of(k), fmt::format("unknown content kind '{}'", k.text));
      auto near = nearest(k.text, content_kinds());
      if (!near.empty()) d.help(fmt::format("did you mean '{}'?", near));
      d.note("the kinds are: machine, world, hud, scenario, batch");
    }
    file.kind = k.text;
    if (!at(Tok::End) && !cur().newline_before) {
      error("E009", cur_range(), fmt::format("expected a line break after the header, got {}", describe(cur())));
      while (!at(Tok::End) && !cur().newline_before) advance();
    }
    file.header_ok = version_ok && kind_ok;
  }

  // ---- entries
  void parse_entry_or_recover(std::vector<Entry>& out, int depth) {
    size_t start = pos_;
    const int32_t start_braces = cur().braces;
    Entry e;
    try {
      parse_entry(e, depth);
      out.push_back(std::move(e));
    } catch (const SyntaxError&) {
      recover(start, start_braces);
      if (!e.key.empty()) {
        Entry broken;
        broken.key = e.key;
        broken.key_range = broken.range = e.key_range;
        broken.broken = true;
        out.push_back(std::move(broken));
      }
    }
  }

  // Skips to the first token that starts a new line at the nesting level where the broken entry began.
  // `start_braces`: the count of braces before the entry's first token (Token::braces).
  void recover(size_t start, int32_t start_braces) {
    if (pos_ == start && !at(Tok::End)) advance();
    int nesting = cur().braces - start_braces;  // the braces the entry opened and left open
    if (nesting < 0) nesting = 0;
    while (!at(Tok::End)) {
      if (nesting == 0 && (cur().newline_before || at(Tok::RBrace))) return;
      if (at(Tok::LBrace)) ++nesting;
      if (at(Tok::RBrace)) --nesting;
      advance();
    }
  }

  void parse_entry(Entry& e, int depth) {
    if (depth > kMaxDepth) {
      error("E026", cur_range(), fmt::format("blocks nested too deep, limit {} levels", kMaxDepth));
      throw ParseAbort{};
    }
    const Token key = cur();
    if (key.kind == Tok::Semicolon) {
      advance();
      throw SyntaxError{};  // an empty entry: skip it quietly
    }
    if (key.kind != Tok::Ident) {
      error("E009", cur_range(), fmt::format("expected a key, got {}", describe(key)))
          .help("an entry starts with a key: `key = value`, `key label... { ... }` or `when condition { ... }`");
      throw SyntaxError{};
    }
    e.key = key.text;
    e.key_range = range_of(key);
    advance();
    if (e.key == "when") {
      e.has_when = true;
      e.when = std::make_unique<Expr>(parse_expr(depth));
    } else {
      // Positional labels, up to the end of the line (gathered first: the entry keeps exactly its
      // own, `joint j revolute` two, without the vector's growth).
      labels_.clear();
      while (!at(Tok::End) && !cur().newline_before && !at(Tok::Equals) && !at(Tok::LBrace) &&
             !at(Tok::RBrace) && !at(Tok::Semicolon) && !at_ident("when")) {
        if (at(Tok::Colon)) {
          error("E009", cur_range(), "unexpected ':'").help(fmt::format("write `{} = value`", e.key));
          throw SyntaxError{};
        }
        labels_.push_back(parse_range(depth));
        if (at(Tok::Comma)) advance();
      }
      e.labels.assign(std::make_move_iterator(labels_.begin()), std::make_move_iterator(labels_.end()));
      if (at(Tok::Equals)) {
        advance();
        e.has_value = true;
        if (at(Tok::End) || cur().newline_before) {
          error("E009", prev_range(), fmt::format("expected a value after '{} ='", e.key));
          throw SyntaxError{};
        }
        e.value = parse_expr(depth);
      }
      if (at_ident("when") && !cur().newline_before) {
        advance();
        e.has_when = true;
        e.when = std::make_unique<Expr>(parse_expr(depth));
      }
    }
    if (at(Tok::LBrace) && !(cur().newline_before && (e.has_value))) {
      e.has_block = true;
      uint32_t open = cur().begin;
      advance();
      Children children(*this, e);
      while (!at(Tok::RBrace)) {
        if (at(Tok::End)) {
          error("E009", SourceRange{source_, open, open + 1}, fmt::format("unclosed block of '{}'", e.key))
              .help("add '}' to close the block");
          e.block_range = {source_, open, cur().begin};
          e.range = e.key_range.to(e.block_range);
          return;
        }
        size_t before = pos_;
        parse_entry_or_recover(pending_, depth + 1);
        if (pos_ == before) advance();
      }
      e.block_range = {source_, open, cur().end};
      advance();
      e.range = e.key_range.to(e.block_range);
      return;
    }
    e.range = e.key_range.to(prev_range());
    // What may follow an entry on the same line.
    if (at(Tok::End) || cur().newline_before || at(Tok::RBrace)) return;
    if (at(Tok::Semicolon)) {
      advance();
      return;
    }
    if (e.has_value && at(Tok::Ident)) return;  // `a = 1  b = 2` on one line
    error("E009", cur_range(), fmt::format("expected a line break after '{}' entry, got {}", e.key, describe(cur())))
        .help("put each entry on its own line or separate entries with ';'");
    throw SyntaxError{};
  }

  // The entries of the blocks being parsed wait on one stack, pending_: a block's children are the
  // top of it from where its `{` was read. At the block's end (or an error's unwinding) they move
  // into the entry's own vector, sized exactly: a syntax tree of 100,000 entries is then built
  // without the growth of 100,000 small vectors (their reallocations and spare capacity).
  struct Children {
    Children(Parser& p, Entry& e) : pending(p.pending_), entry(e), first(p.pending_.size()) {}
    Children(const Children&) = delete;
    Children& operator=(const Children&) = delete;
    ~Children() {
      if (first == 0) {  // the whole stack: the block takes its storage as it is
        entry.children = std::move(pending);
        pending.clear();
        return;
      }
      entry.children.assign(std::make_move_iterator(pending.begin() + static_cast<std::ptrdiff_t>(first)),
                            std::make_move_iterator(pending.end()));
      pending.erase(pending.begin() + static_cast<std::ptrdiff_t>(first), pending.end());
    }
    std::vector<Entry>& pending;
    Entry& entry;
    std::size_t first;
  };

  // ---- expressions
  Expr make(ExprKind k, SourceRange r) {
    Expr x;
    x.kind = k;
    x.range = r;
    return x;
  }
  Expr binary(ExprKind k, Expr a, Expr b) {
    Expr x = make(k, a.range.to(b.range));
    x.args.push_back(std::move(a));
    x.args.push_back(std::move(b));
    return x;
  }
  void enter(int& depth) {
    if (++depth > kMaxDepth) {
      error("E026", cur_range(), fmt::format("expression nested too deep, limit {} levels", kMaxDepth));
      throw ParseAbort{};
    }
  }

  // Counts the `and`/`or` operands of one whole expression (reset at its outermost parse_expr), so
  // that the left-deep trees of long chains stay shallow enough for every recursive walk.
  void term() {
    if (++terms_ >= kMaxTerms) {  // operators: one fewer than the operands
      error("E026", cur_range(), fmt::format("too many terms in one expression, limit {} (`and`/`or` operands)", kMaxTerms))
          .help("split the condition into named conditions (`condition name = ...`)");
      throw ParseAbort{};
    }
  }

  Expr parse_expr(int depth) {
    enter(depth);
    if (expr_level_++ == 0) terms_ = 0;
    struct Leave {
      int& level;
      ~Leave() { --level; }
    } leave{expr_level_};
    Expr x = parse_or(depth);
    if (at_ident("for") && !cur().newline_before) {
      advance();
      Expr d = parse_range(depth);
      // `x > 10 km/h for 2 s deadband 1 km/h` means `x > 10 km/h deadband 1 km/h for 2 s`: the
      // deadband belongs to the comparison, whichever side of `for` it is written.
      if (at_ident("deadband") && !cur().newline_before) {
        if (x.kind != ExprKind::Compare && x.kind != ExprKind::In) {
          error("E031", cur_range(), "a deadband applies to one comparison or range test")
              .help("write it right after the comparison: `x > 10 km/h deadband 1 km/h for 2 s`");
          throw SyntaxError{};
        }
        advance();
        x = binary(ExprKind::Deadband, std::move(x), parse_range(depth));
      }
      x = binary(ExprKind::For, std::move(x), std::move(d));
    }
    return x;
  }
  Expr parse_or(int depth) {
    Expr x = parse_and(depth);
    while (at_ident("or")) {
      advance();
      term();
      x = binary(ExprKind::Or, std::move(x), parse_and(depth));
    }
    return x;
  }
  Expr parse_and(int depth) {
    Expr x = parse_not(depth);
    while (at_ident("and")) {
      advance();
      term();
      x = binary(ExprKind::And, std::move(x), parse_not(depth));
    }
    return x;
  }
  Expr parse_not(int depth) {
    enter(depth);
    if (at_ident("not")) {
      SourceRange r = cur_range();
      advance();
      Expr a = parse_not(depth);
      Expr x = make(ExprKind::Not, r.to(a.range));
      x.args.push_back(std::move(a));
      return x;
    }
    if (at_ident("enter")) {
      SourceRange r = cur_range();
      advance();
      Expr a = parse_cmp(depth);
      if (!at_ident("leave")) {
        error("E009", cur_range(), fmt::format("expected 'leave' after the enter condition, got {}", describe(cur())))
            .help("write `enter <condition> leave <condition>`");
        throw SyntaxError{};
      }
      advance();
      Expr b = parse_cmp(depth);
      Expr x = binary(ExprKind::Latch, std::move(a), std::move(b));
      x.range = r.to(x.range);
      return x;
    }
    if (at_ident("in")) {  // in zone dump: the vehicle is inside a place of the world
      SourceRange r = cur_range();
      advance();
      Expr x = make(ExprKind::Inside, r);
      x.text = place_kind("in");
      x.args.push_back(place_name("in " + x.text));
      x.range = r.to(x.args[0].range);
      return x;
    }
    return parse_cmp(depth);
  }
  // After `in`: the place kind word (zone, pile or place).
  std::string place_kind(std::string_view after) {
    if (at(Tok::Ident) && (cur().text == "zone" || cur().text == "pile" || cur().text == "place")) {
      std::string k(cur().text);
      advance();
      return k;
    }
    error("E009", cur_range(), fmt::format("expected 'zone', 'pile' or 'place' after '{}', got {}", after, describe(cur())))
        .help("write e.g. `in zone dump` (the vehicle is inside the world's zone 'dump')");
    throw SyntaxError{};
  }
  // The name of a place of the world (`in zone dump`, `distance to pile`).
  Expr place_name(std::string_view after) {
    if (!at(Tok::Ident) || is_keyword(cur().text) || cur().newline_before) {
      error("E009", cur_range(), fmt::format("expected the name of a zone or pile after '{}', got {}", after, describe(cur())))
          .help("places are the world's `zone` and `sand` entries, by name");
      throw SyntaxError{};
    }
    Expr x = make(ExprKind::Name, cur_range());
    x.text = cur().text;
    advance();
    return x;
  }
  Expr parse_cmp(int depth) {
    Expr lhs = parse_range(depth);
    std::optional<CmpOp> op;
    switch (cur().kind) {
      case Tok::Lt: op = CmpOp::Lt; break;
      case Tok::Le: op = CmpOp::Le; break;
      case Tok::Gt: op = CmpOp::Gt; break;
      case Tok::Ge: op = CmpOp::Ge; break;
      case Tok::EqEq: op = CmpOp::Eq; break;
      case Tok::Ne: op = CmpOp::Ne; break;
      default: break;
    }
    Expr x;
    if (op) {
      advance();
      x = binary(ExprKind::Compare, std::move(lhs), parse_range(depth));
      x.op = *op;
    } else if (at_ident("in")) {
      advance();
      Expr r = parse_range(depth);
      x = binary(ExprKind::In, std::move(lhs), std::move(r));
    } else {
      return lhs;
    }
    if (at_ident("deadband") && !cur().newline_before) {
      advance();
      x = binary(ExprKind::Deadband, std::move(x), parse_range(depth));
    }
    return x;
  }
  Expr parse_range(int depth) {
    Expr lo = parse_unary(depth);
    if (!at(Tok::DotDot)) return lo;
    advance();
    Expr hi = parse_unary(depth);
    // A unit written on one end only applies to both (0..2500 rpm).
    if (lo.kind == ExprKind::Number && hi.kind == ExprKind::Number) {
      if (!lo.has_unit && hi.has_unit) apply_unit(lo, hi);
      else if (lo.has_unit && !hi.has_unit) apply_unit(hi, lo);
    }
    return binary(ExprKind::Range, std::move(lo), std::move(hi));
  }
  static void apply_unit(Expr& bare, const Expr& with) {
    double factor = with.written != 0.0 ? (with.number - with.offset) / with.written : unit_factor(with);
    bare.number = bare.written * factor + with.offset;
    bare.offset = with.offset;
    bare.dim = with.dim;
    bare.has_unit = true;
    bare.text = with.text;
  }
  static double unit_factor(const Expr& x) {
    auto u = parse_unit(x.text);
    return u ? u->factor : 1.0;
  }
  Expr parse_unary(int depth) {
    if (at(Tok::Minus)) {
      SourceRange r = cur_range();
      advance();
      enter(depth);
      Expr a = parse_unary(depth);
      if (a.kind == ExprKind::Number) {
        a.number = 2.0 * a.offset - a.number;  // -(w f) + offset
        a.written = -a.written;
        a.range = r.to(a.range);
        return a;
      }
      Expr x = make(ExprKind::Neg, r.to(a.range));
      x.args.push_back(std::move(a));
      return x;
    }
    return parse_primary(depth);
  }

  // A unit may follow a number on the same line: names of the unit table (and %), joined by
  // spaces, '*' or '/', each with an optional integer power.
  bool unit_name_ahead() const {
    if (cur().newline_before) return false;
    if (at(Tok::Percent)) return true;
    if (!at(Tok::Ident) || is_keyword(cur().text)) return false;
    Tok next = peek().kind;
    if (!peek().newline_before && next == Tok::Equals) return false;  // `key = ...`: a new entry
    return true;
  }
  void parse_unit_suffix(Expr& x) {
    Unit unit;
    std::string text;
    bool divide = false;
    while (true) {
      if (!unit_name_ahead()) break;
      const Token t = cur();
      std::string name(t.kind == Tok::Percent ? "%" : t.text);
      auto u = find_unit(name);
      if (!u) {
        if (!text.empty() && !divide) break;  // "1 m label": stop the unit before a non-unit name
        std::vector<std::string_view> names;
        for (const auto& entry : unit_table()) names.push_back(entry.name);
        Diagnostic& d = error("E010", cur_range(), fmt::format("unknown unit '{}'", name));
        auto near = nearest(name, names);
        if (!near.empty()) d.help(fmt::format("did you mean '{}'?", near));
        d.note("units: m cm mm km kg t s ms min h Hz rad deg arcmin rpm N kN Pa kPa bar MPa L mL W kW J K degC (\u00b0C) "
               "%, and products/quotients such as km/h, N m, L/min, m^3");
        throw SyntaxError{};
      }
      const bool offset_unit = u->offset != 0.0;
      if (offset_unit != false && (!text.empty() || divide)) {
        error("E010", prev_range().to(cur_range()),
              fmt::format("'{}' is a temperature reading and stands alone: write a rate or a product in K (K/s)", name));
        throw SyntaxError{};
      }
      advance();
      if (offset_unit) {
        if ((at(Tok::Caret) || at(Tok::Slash) || at(Tok::Star) || (unit_name_ahead() && find_unit(cur().text))) &&
            !cur().newline_before) {
          error("E010", cur_range(),
                fmt::format("'{}' is a temperature reading and stands alone: write a rate or a product in K (K/s)",
                            name));
          throw SyntaxError{};
        }
        x.has_unit = true;
        x.dim = u->dim;
        x.number = x.written * u->factor + u->offset;
        x.offset = u->offset;
        x.text = name;
        x.range = x.range.to(prev_range());
        return;
      }
      int power = 1;
      std::string power_text;
      if (at(Tok::Caret) && !cur().newline_before) {
        advance();
        bool negative = false;
        if (at(Tok::Minus)) { negative = true; advance(); }
        if (!at(Tok::Number) || cur().number != std::floor(cur().number) || cur().number > 9) {
          error("E010", cur_range(), "expected a whole power from 1 to 9 after '^' in a unit");
          throw SyntaxError{};
        }
        power = static_cast<int>(cur().number) * (negative ? -1 : 1);
        power_text = fmt::format("^{}", power);
        advance();
      }
      double factor = 1.0;
      for (int k = 0; k < std::abs(power); ++k) factor *= u->factor;
      if (power < 0) factor = 1.0 / factor;
      Dim dim = u->dim.pow(power);
      if (divide) {
        unit.factor /= factor;
        unit.dim = unit.dim / dim;
        text += "/";
      } else {
        unit.factor *= factor;
        unit.dim = unit.dim * dim;
        if (!text.empty()) text += " ";
      }
      text += name + power_text;
      divide = false;
      if (at(Tok::Slash) && !cur().newline_before) {
        advance();
        divide = true;
        if (!unit_name_ahead()) {
          error("E010", prev_range(), "expected a unit after '/'");
          throw SyntaxError{};
        }
      } else if (at(Tok::Star) && !cur().newline_before) {
        advance();
        if (!unit_name_ahead()) {
          error("E010", prev_range(), "expected a unit after '*'");
          throw SyntaxError{};
        }
      }
    }
    if (text.empty()) return;
    x.has_unit = true;
    x.dim = unit.dim;
    x.number = x.written * unit.factor;
    x.text = text;
    x.range = x.range.to(prev_range());
  }

  Expr parse_primary(int depth) {
    const Token t = cur();
    SourceRange r = cur_range();
    switch (t.kind) {
      case Tok::Number: {
        advance();
        Expr x = make(ExprKind::Number, r);
        x.number = x.written = t.number;
        parse_unit_suffix(x);
        return x;
      }
      case Tok::String: {
        advance();
        Expr x = make(ExprKind::String, r);
        x.text = t.text;
        return x;
      }
      case Tok::Colour: {
        advance();
        Expr x = make(ExprKind::Colour, r);
        x.number = t.number;
        return x;
      }
      case Tok::Ident: {
        if (is_keyword(t.text)) {
          error("E009", r, fmt::format("expected a value, got the keyword '{}'", t.text));
          throw SyntaxError{};
        }
        advance();
        if (t.text == "true" || t.text == "false" || t.text == "on" || t.text == "off") {
          Expr x = make(ExprKind::Bool, r);
          x.number = (t.text == "true" || t.text == "on") ? 1.0 : 0.0;
          x.text = t.text;
          return x;
        }
        if (t.text == "distance" && at_ident("to") && !cur().newline_before) {  // distance to pile
          advance();
          Expr x = make(ExprKind::Distance, r);
          x.args.push_back(place_name("distance to"));
          x.range = r.to(x.args[0].range);
          return x;
        }
        if (at(Tok::LParen) && !cur().newline_before) {
          advance();
          Expr x = make(ExprKind::Call, r);
          x.text = t.text;
          if (!at(Tok::RParen)) {
            x.args.push_back(parse_expr(depth));
            while (at(Tok::Comma)) {
              advance();
              x.args.push_back(parse_expr(depth));
            }
          }
          expect(Tok::RParen, fmt::format("to close the arguments of '{}'", t.text));
          x.range = r.to(prev_range());
          return x;
        }
        Expr x = make(ExprKind::Name, r);
        x.text = t.text;
        return x;
      }
      case Tok::LParen: {
        advance();
        enter(depth);
        Expr first = parse_expr(depth);
        if (at(Tok::RParen)) {
          advance();
          first.range = r.to(prev_range());
          return first;
        }
        Expr x = make(ExprKind::Tuple, r);
        x.args.reserve(3);  // most tuples are vectors: one allocation, no growth
        x.args.push_back(std::move(first));
        while (at(Tok::Comma)) {
          advance();
          x.args.push_back(parse_expr(depth));
        }
        expect(Tok::RParen, "to close the tuple");
        x.range = r.to(prev_range());
        // A unit after the tuple applies to its components written without one: (10, 0) m.
        if (unit_name_ahead()) {
          Expr unit = make(ExprKind::Number, prev_range());
          unit.written = unit.number = 1.0;
          parse_unit_suffix(unit);
          for (auto& c : x.args)
            if (c.kind == ExprKind::Number && !c.has_unit) {
              c.number = c.written * unit.number;
              c.dim = unit.dim;
              c.has_unit = true;
              c.text = unit.text;
            }
          x.range = r.to(prev_range());
        }
        return x;
      }
      case Tok::LBracket: {
        advance();
        enter(depth);
        Expr x = make(ExprKind::List, r);
        if (!at(Tok::RBracket)) {
          x.args.push_back(parse_expr(depth));
          while (at(Tok::Comma)) {
            advance();
            if (at(Tok::RBracket)) break;  // trailing comma
            x.args.push_back(parse_expr(depth));
          }
        }
        expect(Tok::RBracket, "to close the list");
        x.range = r.to(prev_range());
        return x;
      }
      default:
        error("E009", r, fmt::format("expected a value, got {}", describe(t)));
        throw SyntaxError{};
    }
  }

  static constexpr size_t kRing = 4;  // tokens pos_ - 1, pos_ and pos_ + 1 (a power of two)
  Lexer& lexer_;
  std::array<Token, kRing> ring_;
  size_t pos_ = 0;
  int source_;
  Diagnostics& diags_;
  int errors_ = 0;
  int expr_level_ = 0;  // parse_expr calls under way
  int terms_ = 0;       // `and`/`or` operands of the current outermost expression
  std::vector<Entry> pending_;  // entries of the open blocks (Children)
  std::vector<Expr> labels_;    // the labels of the entry being read
};

// The first of the lexer's two runs over a file: reports its errors.
Lexer lex_errors(const SourceFile& f, int source, Diagnostics& diags) {
  Lexer lexer(f, source, &diags);
  lexer.skip_to_end();
  return lexer;
}

}  // namespace

File parse_file(const SourceManager& sources, int source, Diagnostics& diags) {
  const SourceFile& f = sources.file(source);
  if (f.text.size() > kMaxFileSize) {
    diags.error("E026", SourceRange{source, 0, 0}, fmt::format("file larger than {} MB", kMaxFileSize >> 20));
    File file;
    file.source = source;
    return file;
  }
  // Lexical errors are reported before the parser's and count against its budget, so a file with
  // one is lexed twice (errors first, then quietly for the parser). Nearly every file has none: it
  // is parsed in one pass, and only if the lexer meets an error are the parser's reports taken
  // back and the file read again in two.
  const std::size_t mark = diags.all().size();
  {
    Lexer lexer(f, source, nullptr);
    Parser parser(lexer, source, diags);
    File file = parser.parse_file(f.text);
    lexer.skip_to_end();  // the rest of a file whose parse stopped early
    if (lexer.errors() == 0) return file;
  }
  diags.roll_back(mark);
  const Lexer lexed = lex_errors(f, source, diags);
  Lexer lexer(f, source, nullptr);
  Parser parser(lexer, source, diags, lexed.errors());
  File file = parser.parse_file(f.text);
  file.aborted = file.aborted || lexed.stopped();
  return file;
}

bool parse_expr(const SourceManager& sources, int source, Diagnostics& diags, Expr& out) {
  lex_errors(sources.file(source), source, diags);
  Lexer lexer(sources.file(source), source, nullptr);
  Parser parser(lexer, source, diags);  // a lone value: the parser's budget leaves out the lexer's errors
  return parser.parse_lone_expr(out);
}

}  // namespace hudsim::dsl
