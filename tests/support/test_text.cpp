#include <support/text.hpp>

#include <string>
#include <string_view>
#include <vector>

#include <gtest/gtest.h>

namespace {

using fuzzynav::support::join;
using fuzzynav::support::quote_for_message;
using fuzzynav::support::strip_utf8_bom;
using fuzzynav::support::xml_escape;

TEST(SupportText, StripsOneLeadingByteOrderMark) {
  EXPECT_EQ(strip_utf8_bom("\xEF\xBB\xBF"
                           "Engine: x"),
            "Engine: x");
  EXPECT_EQ(strip_utf8_bom("Engine: x"), "Engine: x");
  EXPECT_EQ(strip_utf8_bom(""), "");
  EXPECT_EQ(strip_utf8_bom("\xEF\xBB"), "\xEF\xBB");  // a part of one is kept
  EXPECT_EQ(strip_utf8_bom("\xEF\xBB\xBF\xEF\xBB\xBFx"), "\xEF\xBB\xBFx");
  EXPECT_EQ(strip_utf8_bom("a\xEF\xBB\xBF"), "a\xEF\xBB\xBF");
}

TEST(SupportText, XmlEscapeCoversTheFiveSpecialCharacters) {
  EXPECT_EQ(xml_escape(R"(a<b>&"c"'d')"), "a&lt;b&gt;&amp;&quot;c&quot;&#39;d&#39;");
  EXPECT_EQ(xml_escape("plain text, \xC3\xA9t\xC3\xA9"), "plain text, \xC3\xA9t\xC3\xA9");
  EXPECT_EQ(xml_escape(""), "");
  EXPECT_EQ(xml_escape("&amp;"), "&amp;amp;");  // never "already escaped"
}

TEST(SupportText, JoinPutsTheSeparatorBetweenItemsOnly) {
  const std::vector<std::string> three = {"a", "bc", ""};
  EXPECT_EQ(join(three), "a, bc, ");
  EXPECT_EQ(join(three, "|"), "a|bc|");
  EXPECT_EQ(join(std::vector<std::string>{"only"}), "only");
  EXPECT_EQ(join(std::vector<std::string>{}), "");
  const std::vector<std::string_view> views = {"x", "y"};
  EXPECT_EQ(join(views, " or "), "x or y");
  EXPECT_EQ(join(std::vector<std::string_view>{}, "-"), "");
}

TEST(SupportText, QuoteForMessageReplacesControlsAndCuts) {
  EXPECT_EQ(quote_for_message("hot", 60), "'hot'");
  EXPECT_EQ(quote_for_message("", 60), "''");
  EXPECT_EQ(quote_for_message("a\tb\nc\x7F"
                              "d",
                              60),
            "'a?b?c?d'");
  EXPECT_EQ(quote_for_message("abcdef", 6), "'abcdef'");
  EXPECT_EQ(quote_for_message("abcdefg", 6), "'abcdef...'");
  EXPECT_EQ(quote_for_message("\xC3\xA9", 60), "'\xC3\xA9'");  // UTF-8 bytes kept
}

}  // namespace
