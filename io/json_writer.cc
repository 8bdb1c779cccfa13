#include "cdsp/io/json_writer.h"

#include <cmath>
#include <cstdio>

#include "cdsp/io/mesh_formats.h"

namespace cdsp {

void JsonWriter::Separate() {
  if (after_key_) {
    after_key_ = false;
    return;
  }
  if (!first_.empty()) {
    if (!first_.back()) out_ += ',';
    first_.back() = false;
  }
}

JsonWriter& JsonWriter::BeginObject() {
  Separate();
  out_ += '{';
  first_.push_back(true);
  return *this;
}

JsonWriter& JsonWriter::EndObject() {
  out_ += '}';
  first_.pop_back();
  return *this;
}

JsonWriter& JsonWriter::BeginArray() {
  Separate();
  out_ += '[';
  first_.push_back(true);
  return *this;
}

JsonWriter& JsonWriter::EndArray() {
  out_ += ']';
  first_.pop_back();
  return *this;
}

JsonWriter& JsonWriter::Key(const std::string& key) {
  Separate();
  AppendString(key);
  out_ += ':';
  after_key_ = true;
  return *this;
}

JsonWriter& JsonWriter::Value(double value) {
  Separate();
  if (std::isfinite(value)) {
    internal::AppendNumber(value, out_);
  } else {
    out_ += "null";
  }
  return *this;
}

JsonWriter& JsonWriter::Value(long long value) {
  Separate();
  internal::AppendNumber(value, out_);
  return *this;
}

JsonWriter& JsonWriter::Value(bool value) {
  Separate();
  out_ += value ? "true" : "false";
  return *this;
}

JsonWriter& JsonWriter::Value(const std::string& value) {
  Separate();
  AppendString(value);
  return *this;
}

void JsonWriter::AppendString(const std::string& value) {
  std::string escaped = "\"";
  for (unsigned char c : value) {
    switch (c) {
      case '"':
        escaped += "\\\"";
        break;
      case '\\':
        escaped += "\\\\";
        break;
      case '\n':
        escaped += "\\n";
        break;
      case '\t':
        escaped += "\\t";
        break;
      case '\r':
        escaped += "\\r";
        break;
      default:
        if (c < 0x20) {
          char code[8];
          std::snprintf(code, sizeof code, "\\u%04x", c);
          escaped += code;
        } else {
          escaped += static_cast<char>(c);
        }
    }
  }
  escaped += '"';
  out_ += escaped;
}

JsonWriter& JsonWriter::Value(const std::vector<double>& values) {
  BeginArray();
  for (double v : values) Value(v);
  return EndArray();
}

}  // namespace cdsp
