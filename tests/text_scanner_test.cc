// The mesh readers' line and token scanner, and its exact number parsing.
#include "cdsp/io/text_scanner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <string_view>
#include <vector>

namespace cdsp::internal {
namespace {

std::vector<std::string> Tokens(TextScanner& scanner) {
  std::vector<std::string> tokens;
  std::string_view token;
  while (scanner.NextToken(&token)) tokens.emplace_back(token);
  return tokens;
}

TEST(TextScanner, LinesTokensCommentsAndLineNumbers) {
  // CRLF and LF ends, a comment, a blank line, tabs, no final newline.
  TextScanner scanner("OFF\r\n# comment\n\n  4\t2  0 \r\nv 1 2");
  ASSERT_TRUE(scanner.NextContentLine('#'));
  EXPECT_EQ(scanner.line_number(), 1);
  EXPECT_EQ(Tokens(scanner), std::vector<std::string>{"OFF"});
  ASSERT_TRUE(scanner.NextContentLine('#'));
  EXPECT_EQ(scanner.line_number(), 4);  // past the comment and the blank
  std::string_view first;
  ASSERT_TRUE(scanner.NextToken(&first));
  EXPECT_EQ(first, "4");
  EXPECT_EQ(scanner.rest(), "\t2  0 ");  // the '\r' is not part of the line
  EXPECT_EQ(Tokens(scanner), (std::vector<std::string>{"2", "0"}));
  EXPECT_EQ(scanner.position(),
            std::string_view("OFF\r\n# comment\n\n  4\t2  0 \r\n").size());
  ASSERT_TRUE(scanner.NextContentLine(0));
  EXPECT_EQ(Tokens(scanner), (std::vector<std::string>{"v", "1", "2"}));
  EXPECT_FALSE(scanner.NextContentLine('#'));
  EXPECT_FALSE(scanner.NextLine());
  EXPECT_EQ(scanner.line_number(), 5);
}

TEST(TextScanner, WithoutACommentCharacterEveryNonBlankLineIsContent) {
  TextScanner scanner("# kept\n \t \n");
  ASSERT_TRUE(scanner.NextContentLine(0));
  EXPECT_EQ(Tokens(scanner), (std::vector<std::string>{"#", "kept"}));
  EXPECT_FALSE(scanner.NextContentLine(0));  // the blank line is skipped
}

TEST(ParseNumber, WholeTokensOnlyCorrectlyRounded) {
  double x = 0;
  EXPECT_TRUE(ParseNumber("0.1", &x));
  EXPECT_EQ(x, 0.1);
  EXPECT_TRUE(ParseNumber("+2.5e-3", &x));
  EXPECT_EQ(x, 2.5e-3);
  EXPECT_TRUE(ParseNumber("-0", &x));
  EXPECT_TRUE(std::signbit(x));
  // Near the middle of two doubles: the nearest, not a locale's guess.
  EXPECT_TRUE(ParseNumber("9007199254740993", &x));
  EXPECT_EQ(x, 9007199254740992.0);
  EXPECT_TRUE(ParseNumber("nan", &x));  // so that validation names it
  EXPECT_TRUE(std::isnan(x));
  EXPECT_TRUE(ParseNumber("inf", &x));
  EXPECT_TRUE(std::isinf(x));
  for (const char* bad : {"", "1.5x", "1,5", "--1", "+", " 1", "0x10"})
    EXPECT_FALSE(ParseNumber(bad, &x)) << bad;
  long long n = 0;
  EXPECT_TRUE(ParseNumber("+42", &n));
  EXPECT_EQ(n, 42);
  EXPECT_TRUE(ParseNumber("-7", &n));
  EXPECT_EQ(n, -7);
  for (const char* bad : {"1.0", "3e2", "99999999999999999999", "7 "})
    EXPECT_FALSE(ParseNumber(bad, &n)) << bad;
}

}  // namespace
}  // namespace cdsp::internal
