#include "view/json_message.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "common/error.h"

namespace myospace {
namespace {

class Parser {
 public:
  explicit Parser(const std::string& text) : m_text(text) {}

  JsonObject object() {
    JsonObject out;
    skipSpace();
    expect('{');
    skipSpace();
    if (peek() == '}') {
      ++m_at;
    } else {
      for (;;) {
        skipSpace();
        const size_t key_at = m_at;
        const std::string key = string();
        skipSpace();
        expect(':');
        skipSpace();
        JsonValue v = value();
        if (!out.emplace(key, std::move(v)).second) fail(key_at, "key \"" + key + "\" appears twice");
        skipSpace();
        if (peek() == ',') {
          ++m_at;
          continue;
        }
        expect('}');
        break;
      }
    }
    skipSpace();
    if (m_at != m_text.size()) fail(m_at, "text after the object");
    return out;
  }

 private:
  [[noreturn]] void fail(size_t at, const std::string& what) const {
    throw InputError("message: at byte " + std::to_string(at) + ": " + what);
  }
  char peek() const { return m_at < m_text.size() ? m_text[m_at] : '\0'; }
  void skipSpace() {
    while (m_at < m_text.size() && std::isspace(static_cast<unsigned char>(m_text[m_at]))) ++m_at;
  }
  void expect(char c) {
    if (peek() != c)
      fail(m_at, std::string("expected '") + c + "', found " +
                     (m_at < m_text.size() ? "'" + std::string(1, m_text[m_at]) + "'" : std::string("the end")));
    ++m_at;
  }
  std::string string() {
    expect('"');
    std::string out;
    for (;;) {
      if (m_at >= m_text.size()) fail(m_at, "unterminated string");
      const char c = m_text[m_at++];
      if (c == '"') return out;
      if (static_cast<unsigned char>(c) < 0x20) fail(m_at - 1, "control character in a string");
      if (c != '\\') {
        out += c;
        continue;
      }
      if (m_at >= m_text.size()) fail(m_at, "unterminated escape");
      const char e = m_text[m_at++];
      switch (e) {
        case '"': out += '"'; break;
        case '\\': out += '\\'; break;
        case '/': out += '/'; break;
        case 'b': out += '\b'; break;
        case 'f': out += '\f'; break;
        case 'n': out += '\n'; break;
        case 'r': out += '\r'; break;
        case 't': out += '\t'; break;
        case 'u': {
          if (m_at + 4 > m_text.size()) fail(m_at, "short \\u escape");
          unsigned code = 0;
          for (int k = 0; k < 4; ++k) {
            const char h = m_text[m_at++];
            if (!std::isxdigit(static_cast<unsigned char>(h))) fail(m_at - 1, "bad hex digit in \\u escape");
            code = code * 16 + static_cast<unsigned>(std::isdigit(static_cast<unsigned char>(h)) ? h - '0' : (std::tolower(h) - 'a' + 10));
          }
          if (code < 0x80) {
            out += static_cast<char>(code);
          } else if (code < 0x800) {
            out += static_cast<char>(0xC0 | (code >> 6));
            out += static_cast<char>(0x80 | (code & 0x3F));
          } else {
            out += static_cast<char>(0xE0 | (code >> 12));
            out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
            out += static_cast<char>(0x80 | (code & 0x3F));
          }
          break;
        }
        default:
          fail(m_at - 1, std::string("bad escape \\") + e);
      }
    }
  }
  double number() {
    const size_t start = m_at;
    if (peek() == '-') ++m_at;
    if (!std::isdigit(static_cast<unsigned char>(peek()))) fail(start, "not a value");
    while (std::isdigit(static_cast<unsigned char>(peek()))) ++m_at;
    if (peek() == '.') {
      ++m_at;
      if (!std::isdigit(static_cast<unsigned char>(peek()))) fail(m_at, "digits expected after '.'");
      while (std::isdigit(static_cast<unsigned char>(peek()))) ++m_at;
    }
    if (peek() == 'e' || peek() == 'E') {
      ++m_at;
      if (peek() == '+' || peek() == '-') ++m_at;
      if (!std::isdigit(static_cast<unsigned char>(peek()))) fail(m_at, "digits expected in the exponent");
      while (std::isdigit(static_cast<unsigned char>(peek()))) ++m_at;
    }
    const std::string text = m_text.substr(start, m_at - start);
    errno = 0;
    const double v = std::strtod(text.c_str(), nullptr);
    if (errno == ERANGE && std::isinf(v)) fail(start, "number " + text + " is out of range");
    if (!std::isfinite(v)) fail(start, "number " + text + " is not finite");
    return v;
  }
  bool word(const char* w) {
    const std::string s(w);
    if (m_text.compare(m_at, s.size(), s) != 0) return false;
    m_at += s.size();
    return true;
  }
  JsonValue value() {
    JsonValue v;
    const char c = peek();
    if (c == '"') {
      v.kind = JsonValue::Kind::String;
      v.string = string();
    } else if (c == '[') {
      ++m_at;
      v.kind = JsonValue::Kind::NumberArray;
      skipSpace();
      if (peek() == ']') {
        ++m_at;
        return v;
      }
      for (;;) {
        skipSpace();
        if (v.numbers.size() >= 64) fail(m_at, "array longer than 64 numbers");
        v.numbers.push_back(number());
        skipSpace();
        if (peek() == ',') {
          ++m_at;
          continue;
        }
        expect(']');
        break;
      }
    } else if (c == '{') {
      fail(m_at, "nested objects are not accepted");
    } else if (word("true")) {
      v.kind = JsonValue::Kind::Bool;
      v.boolean = true;
    } else if (word("false")) {
      v.kind = JsonValue::Kind::Bool;
    } else if (word("null")) {
      v.kind = JsonValue::Kind::Null;
    } else {
      v.kind = JsonValue::Kind::Number;
      v.number = number();
    }
    return v;
  }

  const std::string& m_text;
  size_t m_at = 0;
};

}  // namespace

JsonObject parseFlatJsonObject(const std::string& text) { return Parser(text).object(); }

}  // namespace myospace
