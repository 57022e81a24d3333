#include <support/json_location.hpp>

#include <string>

#include <gtest/gtest.h>

namespace {

namespace sp = fuzzynav::support;
using Json = nlohmann::ordered_json;

TEST(SupportJsonPointer, EscapesTildeAndSlashPerRfc6901) {
  EXPECT_EQ(sp::json_pointer::token("a/b~c"), "a~1b~0c");
  EXPECT_EQ(sp::json_pointer::token("~1"), "~01");  // '~' first, so "~1" is not read back as '/'
  EXPECT_EQ(sp::json_pointer::child("/inputs", "x/y"), "/inputs/x~1y");
  EXPECT_EQ(sp::json_pointer::child("", "inputs"), "/inputs");
  EXPECT_EQ(sp::json_pointer::child("/inputs", std::size_t{12}), "/inputs/12");
  EXPECT_EQ(sp::json_pointer::child("/a", ""), "/a/");
}

TEST(SupportLineColumn, CountsLinesAndUtf8Characters) {
  const std::string text = "{\n  \"n\xC3\xA9\": x\n}";
  EXPECT_EQ(sp::line_column(text, 0), "1:1");
  EXPECT_EQ(sp::line_column(text, 1), "1:1");  // the character read last: '{'
  EXPECT_EQ(sp::line_column(text, 2), "1:2");  // the newline ends line 1
  EXPECT_EQ(sp::line_column(text, 3), "2:1");
  // 'x' is byte 11 (1-based 12) and character 9 of line 2 ("é" is two bytes).
  EXPECT_EQ(text[11], 'x');
  EXPECT_EQ(sp::line_column(text, 12), "2:9");
  EXPECT_EQ(sp::line_column(text, 1000), "3:2");  // past the end: the end
}

TEST(SupportNulByte, LocatesTheFirstNul) {
  EXPECT_FALSE(sp::nul_byte_error("{\"a\": 1}").has_value());
  const std::string text = std::string("{\n \"a\"") + '\0' + "}" + '\0';
  ASSERT_TRUE(sp::nul_byte_error(text).has_value());
  EXPECT_EQ(*sp::nul_byte_error(text),
            "2:5: malformed JSON: a NUL byte (JSON text cannot contain one)");
}

TEST(SupportPreview, ShortValuesAreWhole) {
  EXPECT_EQ(sp::json_preview(Json::parse(R"([1, 2.5, "x", null, true])")),
            R"([1, 2.5, "x", null, true])");
  EXPECT_EQ(sp::json_preview(Json::parse(R"({"a": [1], "b": {}})")), R"({"a": [1], "b": {}})");
}

TEST(SupportPreview, LongAndDeepValuesAreCut) {
  Json long_array = Json::array();
  for (int i = 0; i < 1000; ++i) long_array.push_back(i);
  const std::string shown = sp::json_preview(long_array);
  EXPECT_EQ(shown.size(), 60U + 3U);
  EXPECT_TRUE(shown.ends_with("..."));
  EXPECT_TRUE(shown.starts_with("[0, 1, 2, "));
  EXPECT_EQ(sp::json_preview(Json::parse("[[[[[1]]]]]")), "[[[[...]]]]");
  // Very deep nesting is not walked (no recursion per level).
  Json deep = 1;
  for (int i = 0; i < 100000; ++i) deep = Json::array({std::move(deep)});
  EXPECT_EQ(sp::json_preview(deep), "[[[[...]]]]");
  // Never cut inside a UTF-8 sequence.
  std::string text;
  for (int i = 0; i < 100; ++i) text += "\xC3\xA9";
  const std::string cut = sp::json_preview(Json(text));
  ASSERT_TRUE(cut.ends_with("..."));
  const std::string body = cut.substr(0, cut.size() - 3);
  EXPECT_EQ((body.size() - 1) % 2, 0U) << "cut inside a two-byte character";
}

TEST(SupportPreview, AStyleSetsTheBounds) {
  Json long_array = Json::array();
  for (int i = 0; i < 1000; ++i) long_array.push_back(i);
  const sp::PreviewStyle style{.max_chars = 60, .cut_at = 57, .max_depth = 2};
  EXPECT_EQ(sp::json_preview(long_array, style).size(), 60U);
  EXPECT_EQ(sp::json_preview(Json::parse("[[[[[1]]]]]"), style), "[[[...]]]");
  // Up to max_chars a rendering is whole, even beyond cut_at.
  const Json fifty_nine = Json(std::string(57, 'a'));  // 59 characters with the quotes
  EXPECT_EQ(sp::json_preview(fifty_nine, style), "\"" + std::string(57, 'a') + "\"");
}

TEST(SupportPreview, BytesThatAreNotUtf8AreReplaced) {
  const std::string shown =
      sp::json_preview(Json(std::string("a\xFF"
                                        "b")));
  EXPECT_EQ(shown,
            "\"a\xEF\xBF\xBD"
            "b\"");
}

}  // namespace
