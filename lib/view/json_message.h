#pragma once
/// @file json_message.h
/// The messages a viewer page sends to `myospace interactive`: one flat JSON object per
/// WebSocket text message, its values strings, numbers, booleans, null or arrays of
/// numbers (docs/viewer.md lists the messages). Anything else is refused with a message
/// naming the position (byte offset) and what was found: nested objects, arrays of other
/// things, duplicate keys, trailing text, bad escapes, numbers out of double range,
/// non-finite numbers.

#include <map>
#include <string>
#include <vector>

namespace myospace {

struct JsonValue {
  enum class Kind { String, Number, Bool, Null, NumberArray } kind = Kind::Null;
  std::string string;
  double number = 0;
  bool boolean = false;
  std::vector<double> numbers;
};

using JsonObject = std::map<std::string, JsonValue>;

/// @throws InputError "message: at byte N: ..." for text that is not such an object.
JsonObject parseFlatJsonObject(const std::string& text);

}  // namespace myospace
