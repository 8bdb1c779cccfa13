#ifndef CDSP_IO_TEXT_SCANNER_H_
#define CDSP_IO_TEXT_SCANNER_H_

#include <charconv>
#include <cstddef>
#include <string_view>

namespace cdsp::internal {

/// Walks a text buffer line by line and, within a line, token by token
/// (tokens are separated by spaces and tabs). Line numbers start at 1.
class TextScanner {
 public:
  explicit TextScanner(std::string_view text) : text_(text) {}

  /// Moves to the next line; false at the end of the text.
  bool NextLine() {
    if (next_ >= text_.size()) return false;
    std::size_t end = text_.find('\n', next_);
    if (end == std::string_view::npos) end = text_.size();
    line_ = text_.substr(next_, end - next_);
    if (!line_.empty() && line_.back() == '\r') line_.remove_suffix(1);
    next_ = end + 1;
    ++line_number_;
    return true;
  }

  /// Moves to the next line that has a token and does not start with
  /// `comment` (0 for none); false at the end of the text.
  bool NextContentLine(char comment) {
    while (NextLine()) {
      const std::size_t first = line_.find_first_not_of(" \t");
      if (first == std::string_view::npos) continue;
      if (comment != 0 && line_[first] == comment) continue;
      return true;
    }
    return false;
  }

  /// The next token of the current line; false when the line has no more.
  bool NextToken(std::string_view* token) {
    const std::size_t begin = line_.find_first_not_of(" \t");
    if (begin == std::string_view::npos) {
      line_ = {};
      return false;
    }
    std::size_t end = line_.find_first_of(" \t", begin);
    if (end == std::string_view::npos) end = line_.size();
    *token = line_.substr(begin, end - begin);
    line_.remove_prefix(end);
    return true;
  }

  /// What is left of the current line.
  std::string_view rest() const { return line_; }
  int line_number() const { return line_number_; }
  /// Byte offset of the start of the next line.
  std::size_t position() const { return next_; }

 private:
  std::string_view text_;
  std::string_view line_;
  std::size_t next_ = 0;
  int line_number_ = 0;
};

/// Parses a whole token as a double (exact: correctly rounded, no locale).
/// "nan" and "inf" parse, so that validation can report them.
inline bool ParseNumber(std::string_view token, double* value) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  const auto result =
      std::from_chars(token.data(), token.data() + token.size(), *value);
  return result.ec == std::errc() && result.ptr == token.data() + token.size();
}

/// Parses a whole token as an integer.
inline bool ParseNumber(std::string_view token, long long* value) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  const auto result =
      std::from_chars(token.data(), token.data() + token.size(), *value);
  return result.ec == std::errc() && result.ptr == token.data() + token.size();
}

}  // namespace cdsp::internal

#endif  // CDSP_IO_TEXT_SCANNER_H_
