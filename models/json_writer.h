#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace cobuild::models {

/// A small streaming JSON writer for reports: objects, arrays, strings,
/// numbers, booleans. Keys keep insertion order, so equal reports are equal
/// byte for byte. Doubles are written with 17 significant digits (round-trip).
class JsonWriter {
 public:
  JsonWriter& BeginObject();
  JsonWriter& EndObject();
  JsonWriter& BeginArray();
  JsonWriter& EndArray();
  /// Writes a key inside an object; the next call writes its value.
  JsonWriter& Key(std::string_view key);
  JsonWriter& String(std::string_view value);
  JsonWriter& Number(double value);  ///< non-finite values are written as null
  JsonWriter& Integer(std::int64_t value);
  JsonWriter& Bool(bool value);
  JsonWriter& Null();

  /// The document; all objects and arrays must be closed.
  const std::string& str() const { return out_; }

 private:
  void BeforeValue();
  void Quote(std::string_view value);
  std::string out_;
  std::vector<bool> first_;  // per open container: no element written yet
  bool after_key_{false};
};

}  // namespace cobuild::models
