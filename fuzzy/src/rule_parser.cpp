// The rule language parser: a hand-written lexer and a recursive-descent
// parser. Only parentheses recurse (bounded by k_max_rule_depth); `and`/`or`
// chains are built iteratively, left-associative.

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include <fuzzy/error.hpp>
#include <fuzzy/rule.hpp>

#include "resolved.hpp"

namespace fuzzy {

namespace detail {

namespace {
constexpr std::array<std::string_view, 12> k_keywords = {
    "if",  "is",   "and",      "or",        "then",   "with",
    "not", "very", "somewhat", "extremely", "seldom", "any",
};

bool is_ascii_alpha(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
bool is_ascii_digit(char c) { return c >= '0' && c <= '9'; }
}  // namespace

bool is_rule_keyword(std::string_view word) noexcept {
  return std::find(k_keywords.begin(), k_keywords.end(), word) != k_keywords.end();
}

bool is_identifier(std::string_view word) noexcept {
  if (word.empty() || !(is_ascii_alpha(word.front()) || word.front() == '_')) return false;
  return std::all_of(word.begin(), word.end(), [](char c) {
    return is_ascii_alpha(c) || is_ascii_digit(c) || c == '_' || c == '.';
  });
}

}  // namespace detail

namespace {

struct HedgeWord {
  std::string_view word;
  Hedge hedge;
};

// The hedges that may precede a term (`any` stands in place of a term).
constexpr std::array<HedgeWord, 5> k_hedge_words = {{
    {"not", Hedge::not_},
    {"very", Hedge::very},
    {"somewhat", Hedge::somewhat},
    {"extremely", Hedge::extremely},
    {"seldom", Hedge::seldom},
}};

bool is_keyword(std::string_view word) { return detail::is_rule_keyword(word); }

std::string to_lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// True when `word` differs from a keyword only by letter case ("Then").
bool is_miscased_keyword(std::string_view word) {
  return !is_keyword(word) && is_keyword(to_lower(word));
}

using detail::is_identifier;

// A name a rule may use: an identifier that is not a keyword.
bool is_name(std::string_view word) { return is_identifier(word) && !is_keyword(word); }

const HedgeWord* find_hedge(std::string_view word) {
  for (const HedgeWord& h : k_hedge_words) {
    if (h.word == word) return &h;
  }
  return nullptr;
}

// Plain decimal or scientific notation: [+-]? (d+ [. d*] | . d+) ([eE] [+-]? d+)?
bool parse_plain_number(std::string_view s, double& value) {
  std::size_t i = 0;
  const std::size_t n = s.size();
  auto digits = [&] {
    const std::size_t start = i;
    while (i < n && std::isdigit(static_cast<unsigned char>(s[i]))) ++i;
    return i - start;
  };
  if (i < n && (s[i] == '+' || s[i] == '-')) ++i;
  const std::size_t sign_end = i;
  std::size_t mantissa = digits();
  if (i < n && s[i] == '.') {
    ++i;
    mantissa += digits();
  }
  if (mantissa == 0) return false;
  if (i < n && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < n && (s[i] == '+' || s[i] == '-')) ++i;
    if (digits() == 0) return false;
  }
  if (i != n) return false;
  // from_chars accepts a leading '-' but not '+'.
  const std::size_t from = (sign_end == 1 && s[0] == '+') ? 1 : 0;
  const auto [ptr, ec] = std::from_chars(s.data() + from, s.data() + n, value);
  return ec == std::errc{} && ptr == s.data() + n;
}

struct Token {
  enum class Type { word, open, close, end };
  Type type = Type::end;
  std::string_view text;
  SourcePos pos;

  bool is(std::string_view keyword) const { return type == Type::word && text == keyword; }
};

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
}

// Reads the text as words (maximal runs of characters other than white space
// and parentheses) and parentheses, one token at a time; after the last token
// it keeps returning `end`, placed just past the end of the text. Columns
// count UTF-8 code points.
class Lexer {
 public:
  explicit Lexer(std::string_view text) : text_(text) {}

  Token next() {
    while (i_ < text_.size() && is_space(text_[i_])) advance();
    if (i_ == text_.size()) return {Token::Type::end, {}, pos_};
    Token t{Token::Type::word, {}, pos_};
    const std::size_t start = i_;
    const char c = text_[i_];
    if (c == '(' || c == ')') {
      t.type = c == '(' ? Token::Type::open : Token::Type::close;
      advance();
    } else {
      while (i_ < text_.size() && !is_space(text_[i_]) && text_[i_] != '(' && text_[i_] != ')') {
        advance();
      }
    }
    t.text = text_.substr(start, i_ - start);
    return t;
  }

 private:
  void advance() {
    const char c = text_[i_++];
    if (c == '\n') {
      ++pos_.line;
      pos_.column = 1;
    } else if ((static_cast<unsigned char>(c) & 0xC0U) != 0x80U) {
      ++pos_.column;
    }
  }

  std::string_view text_;
  std::size_t i_ = 0;
  SourcePos pos_;
};

// A token quoted for a message: 'word', '(' or "end of rule".
std::string quoted(const Token& t) {
  if (t.type == Token::Type::end) return "end of rule";
  constexpr std::size_t k_max_shown = 40;
  std::string shown;
  for (char ch : t.text.substr(0, k_max_shown)) {
    const auto c = static_cast<unsigned char>(ch);
    shown += (c < 0x20 || c == 0x7F) ? '?' : ch;
  }
  if (t.text.size() > k_max_shown) shown += "...";
  return "'" + shown + "'";
}

// How a token reads in a message, with a hint when it is close to valid.
std::string describe(const Token& t) {
  std::string out = quoted(t);
  if (t.type == Token::Type::word) {
    if (is_miscased_keyword(t.text)) {
      out += " (keywords are lower case: '" + to_lower(t.text) + "')";
    } else if (!is_identifier(t.text)) {
      out += " (names are [A-Za-z_][A-Za-z0-9_.]*)";
    }
  }
  return out;
}

std::string format_pos(SourcePos pos) {
  return std::to_string(pos.line) + ":" + std::to_string(pos.column);
}

std::string hedge_list() {
  std::string out;
  for (const HedgeWord& h : k_hedge_words) {
    if (!out.empty()) out += ", ";
    out += h.word;
  }
  return out;
}

class Parser {
 public:
  explicit Parser(std::string_view text) : lexer_(text) {}

  ParsedRule parse() {
    ParsedRule rule;
    const Token first = take();
    if (!first.is("if")) fail(first.pos, "expected 'if', got " + describe(first));
    rule.antecedent = parse_expression(0);
    const Token t = peek();
    if (t.type == Token::Type::close) fail(t.pos, "unbalanced ')'");
    if (!t.is("then")) fail(t.pos, "expected 'and', 'or' or 'then', got " + describe(t));
    take();
    rule.consequents.push_back(parse_consequent("then"));
    while (peek().is("and")) {
      take();
      rule.consequents.push_back(parse_consequent("and"));
    }
    if (peek().is("with")) {
      take();
      const Token w = take();
      if (w.type != Token::Type::word) {
        fail(w.pos, "expected a rule weight in [0, 1] after 'with', got " + describe(w));
      }
      double weight = 0.0;
      if (!parse_plain_number(w.text, weight) || !(weight >= 0.0 && weight <= 1.0)) {
        fail(w.pos, "rule weight must be a number in [0, 1], got " + quoted(w));
      }
      rule.weight = weight;
      const Token rest = peek();
      if (rest.type != Token::Type::end) {
        fail(rest.pos, "expected end of rule after the weight, got " + describe(rest));
      }
      return rule;
    }
    const Token rest = peek();
    if (rest.is("or")) fail(rest.pos, "consequents are joined with 'and', got 'or'");
    if (rest.type != Token::Type::end) {
      fail(rest.pos, "expected 'and', 'with' or end of rule, got " + describe(rest));
    }
    return rule;
  }

 private:
  [[noreturn]] static void fail(SourcePos pos, const std::string& what) {
    throw Error(format_pos(pos) + ": " + what);
  }

  // The token `ahead` places after the current one (at most 1).
  Token peek(std::size_t ahead = 0) {
    while (lookahead_count_ <= ahead) lookahead_[lookahead_count_++] = lexer_.next();
    return lookahead_[ahead];
  }
  Token take() {
    const Token t = peek();
    lookahead_[0] = lookahead_[1];
    --lookahead_count_;
    return t;
  }

  static RuleExpression combine(RuleExpression::Kind kind, RuleExpression lhs, RuleExpression rhs) {
    RuleExpression e;
    e.kind = kind;
    e.operands.reserve(2);
    e.operands.push_back(std::move(lhs));
    e.operands.push_back(std::move(rhs));
    return e;
  }

  RuleExpression parse_expression(std::size_t depth) {
    RuleExpression lhs = parse_conjunction(depth);
    while (peek().is("or")) {
      take();
      lhs = combine(RuleExpression::Kind::disjunction, std::move(lhs), parse_conjunction(depth));
    }
    return lhs;
  }

  RuleExpression parse_conjunction(std::size_t depth) {
    RuleExpression lhs = parse_factor(depth);
    while (peek().is("and")) {
      take();
      lhs = combine(RuleExpression::Kind::conjunction, std::move(lhs), parse_factor(depth));
    }
    return lhs;
  }

  RuleExpression parse_factor(std::size_t depth) {
    const Token t = peek();
    if (t.type == Token::Type::open) {
      if (depth >= k_max_rule_depth) {
        fail(t.pos, "nesting deeper than " + std::to_string(k_max_rule_depth) + " parentheses");
      }
      const SourcePos open_pos = t.pos;
      take();
      RuleExpression inner = parse_expression(depth + 1);
      const Token close = peek();
      if (close.type != Token::Type::close) {
        fail(close.pos, "expected 'and', 'or' or ')' (closing the '(' at " + format_pos(open_pos) +
                            "), got " + describe(close));
      }
      take();
      return inner;
    }
    if (t.type == Token::Type::word && is_name(t.text)) {
      if (++propositions_ > detail::k_max_rule_propositions) {
        fail(t.pos, "too many propositions in one rule (at most " +
                        std::to_string(detail::k_max_rule_propositions) + ")");
      }
      RuleExpression e;
      e.proposition = parse_proposition();
      return e;
    }
    fail(t.pos, "expected a variable or '(', got " + describe(t));
  }

  // After a term: a following name that does not start a proposition of its
  // own (`x is vry cold`) means the term was meant as a hedge.
  void check_after_term(const Token& term) {
    const Token next = peek();
    if (next.type != Token::Type::word || !is_name(next.text) || is_miscased_keyword(next.text)) {
      return;
    }
    if (peek(1).is("is")) return;  // a missing connective, reported by the caller
    if (term.is("any")) fail(next.pos, "'any' takes no term, got " + describe(next));
    std::string what = "unknown hedge " + quoted(term) + " before " + quoted(next) +
                       " (hedges: " + hedge_list() + ")";
    if (find_hedge(to_lower(term.text)) != nullptr) what += "; keywords are lower case";
    fail(term.pos, what);
  }

  // Reads `is hedge*` after a variable, then the term (or `any` when allowed).
  void parse_predicate(std::string_view variable, std::vector<Hedge>& hedges, std::string& term,
                       SourcePos& term_pos, bool allow_any) {
    const Token is = take();
    if (!is.is("is")) {
      fail(is.pos, "expected 'is' after '" + std::string(variable) + "', got " + describe(is));
    }
    std::string_view last = "is";
    while (peek().type == Token::Type::word) {
      const HedgeWord* h = find_hedge(peek().text);
      if (h == nullptr) break;
      if (hedges.size() == detail::k_max_proposition_hedges) {
        fail(peek().pos, "more than " + std::to_string(detail::k_max_proposition_hedges) +
                             " hedges in one proposition");
      }
      hedges.push_back(h->hedge);
      last = take().text;
    }
    const Token t = peek();
    if (t.is("any")) {
      if (!allow_any) fail(t.pos, "'any' is allowed only in antecedents");
      hedges.push_back(Hedge::any);
      term_pos = t.pos;
      take();
      check_after_term(t);
      return;
    }
    if (t.type != Token::Type::word || !is_name(t.text)) {
      fail(t.pos, "expected a term after '" + std::string(last) + "', got " + describe(t));
    }
    term = t.text;
    term_pos = t.pos;
    take();
    check_after_term(t);
  }

  Proposition parse_proposition() {
    Proposition p;
    const Token v = take();
    p.variable = v.text;
    p.variable_pos = v.pos;
    parse_predicate(p.variable, p.hedges, p.term, p.term_pos, true);
    return p;
  }

  Consequent parse_consequent(std::string_view after) {
    Consequent c;
    const Token v = take();
    if (v.type != Token::Type::word || !is_name(v.text)) {
      fail(v.pos,
           "expected an output variable after '" + std::string(after) + "', got " + describe(v));
    }
    c.variable = v.text;
    c.variable_pos = v.pos;
    parse_predicate(c.variable, c.hedges, c.term, c.term_pos, false);
    return c;
  }

  Lexer lexer_;
  std::array<Token, 2> lookahead_{};
  std::size_t lookahead_count_ = 0;
  std::size_t propositions_ = 0;
};

}  // namespace

ParsedRule parse_rule(std::string_view text) { return Parser(text).parse(); }

}  // namespace fuzzy
