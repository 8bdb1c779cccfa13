#ifndef CDSP_IO_JSON_WRITER_H_
#define CDSP_IO_JSON_WRITER_H_

#include <string>
#include <vector>

namespace cdsp {

/// Builds a JSON document in order: objects, arrays, and values. Numbers
/// are written in shortest round-trip form; NaN and infinities, which JSON
/// cannot hold, become null. Keys and strings are escaped.
class JsonWriter {
 public:
  JsonWriter& BeginObject();
  JsonWriter& EndObject();
  JsonWriter& BeginArray();
  JsonWriter& EndArray();
  /// The key of the next value (inside an object).
  JsonWriter& Key(const std::string& key);
  JsonWriter& Value(double value);
  JsonWriter& Value(long long value);
  JsonWriter& Value(int value) { return Value(static_cast<long long>(value)); }
  JsonWriter& Value(bool value);
  JsonWriter& Value(const std::string& value);
  JsonWriter& Value(const char* value) { return Value(std::string(value)); }
  JsonWriter& Value(const std::vector<double>& values);

  /// The document, with a final newline.
  std::string str() const { return out_ + "\n"; }

 private:
  void Separate();
  void AppendString(const std::string& value);
  std::string out_;
  std::vector<bool> first_;  // per open container: no element yet
  bool after_key_ = false;
};

}  // namespace cdsp

#endif  // CDSP_IO_JSON_WRITER_H_
