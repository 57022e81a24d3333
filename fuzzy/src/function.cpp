// The expression language of `function` terms (fuzzylite's Function):
//
//     expr    := or
//     or      := and ("or" and)*
//     and     := compare ("and" compare)*
//     compare := sum (("<" | "<=" | ">" | ">=" | "==" | "!=") sum)*
//     sum     := product (("+" | "-") product)*
//     product := unary (("*" | "/" | "%") unary)*
//     unary   := ("-" | "+" | "!" | "~") unary | power
//     power   := primary ["^" unary]            (right-associative)
//     primary := number | name | name "(" expr ("," expr)* ")" | "(" expr ")"
//
// Comparisons and logical operators give 1 or 0; `and`, `or` and `!` read 1
// as true and anything else as false (fuzzylite's Op::logicalAnd). `%` is
// fmod. Programs are pairs of doubles (opcode, argument).

#include "function.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <string>
#include <system_error>

#include <fuzzy/error.hpp>

namespace fuzzy::detail {
namespace {

enum Op : int {
  op_const = 0,  // push arg
  op_x,          // push x
  op_var,        // push vars[arg]
  op_unary,      // apply unary function arg
  op_binary,     // apply binary function arg
};

enum Unary : int {
  u_neg,
  u_not,
  u_acos,
  u_asin,
  u_atan,
  u_ceil,
  u_cos,
  u_cosh,
  u_exp,
  u_abs,
  u_floor,
  u_log,
  u_log10,
  u_round,
  u_sin,
  u_sinh,
  u_sqrt,
  u_tan,
  u_tanh,
  u_log1p,
  u_acosh,
  u_asinh,
  u_atanh,
};

enum Binary : int {
  b_add,
  b_sub,
  b_mul,
  b_div,
  b_mod,
  b_pow,
  b_lt,
  b_le,
  b_gt,
  b_ge,
  b_eq,
  b_ne,
  b_and,
  b_or,
  b_atan2,
  b_min,
  b_max,
};

struct Named {
  std::string_view name;
  int code;
};

constexpr std::array<Named, 22> k_unary_functions{{
    {"acos", u_acos},   {"asin", u_asin},   {"atan", u_atan},   {"ceil", u_ceil},
    {"cos", u_cos},     {"cosh", u_cosh},   {"exp", u_exp},     {"abs", u_abs},
    {"fabs", u_abs},    {"floor", u_floor}, {"log", u_log},     {"log10", u_log10},
    {"round", u_round}, {"sin", u_sin},     {"sinh", u_sinh},   {"sqrt", u_sqrt},
    {"tan", u_tan},     {"tanh", u_tanh},   {"log1p", u_log1p}, {"acosh", u_acosh},
    {"asinh", u_asinh}, {"atanh", u_atanh},
}};

constexpr std::array<Named, 11> k_binary_functions{{
    {"pow", b_pow},
    {"atan2", b_atan2},
    {"fmod", b_mod},
    {"min", b_min},
    {"max", b_max},
    {"gt", b_gt},
    {"ge", b_ge},
    {"eq", b_eq},
    {"neq", b_ne},
    {"le", b_le},
    {"lt", b_lt},
}};

bool is_name_start(char c) noexcept {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
}
bool is_name_char(char c) noexcept {
  return is_name_start(c) || (c >= '0' && c <= '9') || c == '.';
}

std::string shown(std::string_view s) {
  constexpr std::size_t k_max = 40;
  std::string out;
  for (char ch : s.substr(0, k_max)) {
    const auto c = static_cast<unsigned char>(ch);
    out += (c < 0x20 || c == 0x7F) ? '?' : ch;
  }
  if (s.size() > k_max) out += "...";
  return out;
}

class Compiler {
 public:
  Compiler(std::string_view text, std::span<const std::string> names, std::vector<double>& pool)
      : text_(text), names_(names), pool_(pool), start_(pool.size()) {}

  std::uint32_t run() {
    if (text_.size() > k_max_function_length) {
      fail(0, "expression longer than " + std::to_string(k_max_function_length) + " characters",
           text_.substr(0, 20));
    }
    skip_space();
    if (pos_ == text_.size()) fail(pos_, "empty expression", "");
    parse_or(0);
    skip_space();
    if (pos_ != text_.size()) fail(pos_, "unexpected text", rest());
    return static_cast<std::uint32_t>(pool_.size() - start_);
  }

 private:
  [[noreturn]] void fail(std::size_t at, const std::string& what, std::string_view offending) {
    pool_.resize(start_);
    std::string message = "column " + std::to_string(at + 1) + ": " + what;
    if (!offending.empty()) message += " '" + shown(offending) + "'";
    throw Error(message);
  }

  std::string_view rest() const { return text_.substr(pos_, 12); }

  void skip_space() {
    while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\t')) ++pos_;
  }

  bool eat(std::string_view token) {
    skip_space();
    if (text_.substr(pos_, token.size()) != token) return false;
    // A word operator must not be the start of a longer name.
    if (is_name_start(token[0]) && pos_ + token.size() < text_.size() &&
        is_name_char(text_[pos_ + token.size()])) {
      return false;
    }
    pos_ += token.size();
    return true;
  }

  void emit(int op, double arg) {
    pool_.push_back(static_cast<double>(op));
    pool_.push_back(arg);
  }

  void push(std::size_t at) {
    if (++depth_ > k_max_function_depth) {
      fail(at,
           "expression too deep (more than " + std::to_string(k_max_function_depth) +
               " pending operands)",
           "");
    }
  }
  void pop(std::size_t n) { depth_ -= n; }

  void binary(int code) {
    emit(op_binary, code);
    pop(1);
  }

  void enter(std::size_t at) {
    if (++nesting_ > k_max_function_depth) {
      fail(at,
           "expression nests too deeply (more than " + std::to_string(k_max_function_depth) +
               " levels)",
           "");
    }
  }
  void leave() { --nesting_; }

  void parse_or(std::size_t level) {
    parse_and(level);
    while (eat("or")) {
      parse_and(level);
      binary(b_or);
    }
  }

  void parse_and(std::size_t level) {
    parse_compare(level);
    while (eat("and")) {
      parse_compare(level);
      binary(b_and);
    }
  }

  void parse_compare(std::size_t level) {
    parse_sum(level);
    for (;;) {
      int code = -1;
      if (eat("<=")) {
        code = b_le;
      } else if (eat(">=")) {
        code = b_ge;
      } else if (eat("==")) {
        code = b_eq;
      } else if (eat("!=")) {
        code = b_ne;
      } else if (eat("<")) {
        code = b_lt;
      } else if (eat(">")) {
        code = b_gt;
      } else {
        return;
      }
      parse_sum(level);
      binary(code);
    }
  }

  void parse_sum(std::size_t level) {
    parse_product(level);
    for (;;) {
      if (eat("+")) {
        parse_product(level);
        binary(b_add);
      } else if (eat("-")) {
        parse_product(level);
        binary(b_sub);
      } else {
        return;
      }
    }
  }

  void parse_product(std::size_t level) {
    parse_unary(level);
    for (;;) {
      if (eat("*")) {
        parse_unary(level);
        binary(b_mul);
      } else if (eat("/")) {
        parse_unary(level);
        binary(b_div);
      } else if (eat("%")) {
        parse_unary(level);
        binary(b_mod);
      } else {
        return;
      }
    }
  }

  void parse_unary(std::size_t level) {
    skip_space();
    const std::size_t at = pos_;
    enter(at);
    if (eat("-") || eat("~")) {
      parse_unary(level);
      emit(op_unary, u_neg);
    } else if (eat("!")) {
      parse_unary(level);
      emit(op_unary, u_not);
    } else if (eat("+")) {
      parse_unary(level);
    } else {
      parse_power(level);
    }
    leave();
  }

  void parse_power(std::size_t level) {
    parse_primary(level);
    if (eat("^")) {
      parse_unary(level);
      binary(b_pow);
    }
  }

  void parse_primary(std::size_t level) {
    skip_space();
    const std::size_t at = pos_;
    if (pos_ == text_.size()) fail(pos_, "expected a number, a name or '(' at the end", "");
    const char c = text_[pos_];
    if (c == '(') {
      ++pos_;
      enter(at);
      parse_or(level + 1);
      leave();
      if (!eat(")"))
        fail(pos_, "expected ')' to close the '(' at column " + std::to_string(at + 1), rest());
      return;
    }
    if ((c >= '0' && c <= '9') || c == '.') {
      std::size_t end = pos_;
      while (end < text_.size() && ((text_[end] >= '0' && text_[end] <= '9') || text_[end] == '.'))
        ++end;
      if (end < text_.size() && (text_[end] == 'e' || text_[end] == 'E')) {
        std::size_t e = end + 1;
        if (e < text_.size() && (text_[e] == '+' || text_[e] == '-')) ++e;
        if (e < text_.size() && text_[e] >= '0' && text_[e] <= '9') {
          while (e < text_.size() && text_[e] >= '0' && text_[e] <= '9') ++e;
          end = e;
        }
      }
      double value = 0.0;
      const auto [ptr, ec] = std::from_chars(text_.data() + pos_, text_.data() + end, value);
      if (ec != std::errc{} || ptr != text_.data() + end) {
        fail(pos_, "bad number", text_.substr(pos_, end - pos_));
      }
      pos_ = end;
      push(at);
      emit(op_const, value);
      return;
    }
    if (!is_name_start(c)) fail(pos_, "expected a number, a name or '('", rest());
    std::size_t end = pos_;
    while (end < text_.size() && is_name_char(text_[end])) ++end;
    const std::string_view name = text_.substr(pos_, end - pos_);
    pos_ = end;
    skip_space();
    if (pos_ < text_.size() && text_[pos_] == '(') {
      call(name, at, level);
      return;
    }
    push(at);
    if (name == "x") {
      emit(op_x, 0.0);
      return;
    }
    for (std::size_t k = 0; k < names_.size(); ++k) {
      if (names_[k] == name) {
        emit(op_var, static_cast<double>(k));
        return;
      }
    }
    if (name == "pi") {
      emit(op_const, 3.14159265358979323846);
      return;
    }
    if (name == "nan") {
      emit(op_const, std::numeric_limits<double>::quiet_NaN());
      return;
    }
    if (name == "inf") {
      emit(op_const, std::numeric_limits<double>::infinity());
      return;
    }
    std::string known = "x";
    for (const std::string& n : names_) known += ", " + n;
    fail(at, "unknown variable (variables: " + known + ")", name);
  }

  void call(std::string_view name, std::size_t at, std::size_t level) {
    int unary_code = -1, binary_code = -1;
    for (const Named& f : k_unary_functions) {
      if (f.name == name) unary_code = f.code;
    }
    for (const Named& f : k_binary_functions) {
      if (f.name == name) binary_code = f.code;
    }
    if (unary_code < 0 && binary_code < 0) {
      fail(at, "unknown function (functions: " + function_names() + ")", name);
    }
    ++pos_;  // '('
    enter(at);
    std::size_t args = 0;
    skip_space();
    if (pos_ < text_.size() && text_[pos_] == ')') {
      ++pos_;
    } else {
      for (;;) {
        parse_or(level + 1);
        ++args;
        if (eat(",")) continue;
        if (eat(")")) break;
        fail(pos_, "expected ',' or ')' in the call of " + std::string(name), rest());
      }
    }
    leave();
    const std::size_t wanted = unary_code >= 0 ? 1 : 2;
    if (args != wanted) {
      fail(at,
           std::string(name) + " takes " + std::to_string(wanted) +
               (wanted == 1 ? " argument" : " arguments") + ", got " + std::to_string(args),
           name);
    }
    if (unary_code >= 0) {
      emit(op_unary, unary_code);
    } else {
      binary(binary_code);
    }
  }

  std::string_view text_;
  std::span<const std::string> names_;
  std::vector<double>& pool_;
  std::size_t start_;
  std::size_t pos_ = 0;
  std::size_t depth_ = 0;
  std::size_t nesting_ = 0;
};

double truth(bool b) noexcept { return b ? 1.0 : 0.0; }

double apply_unary(int code, double a) noexcept {
  switch (code) {
    case u_neg:
      return -a;
    case u_not:
      return truth(a != 1.0);
    case u_acos:
      return std::acos(a);
    case u_asin:
      return std::asin(a);
    case u_atan:
      return std::atan(a);
    case u_ceil:
      return std::ceil(a);
    case u_cos:
      return std::cos(a);
    case u_cosh:
      return std::cosh(a);
    case u_exp:
      return std::exp(a);
    case u_abs:
      return std::fabs(a);
    case u_floor:
      return std::floor(a);
    case u_log:
      return std::log(a);
    case u_log10:
      return std::log10(a);
    case u_round:
      return std::round(a);
    case u_sin:
      return std::sin(a);
    case u_sinh:
      return std::sinh(a);
    case u_sqrt:
      return std::sqrt(a);
    case u_tan:
      return std::tan(a);
    case u_tanh:
      return std::tanh(a);
    case u_log1p:
      return std::log1p(a);
    case u_acosh:
      return std::acosh(a);
    case u_asinh:
      return std::asinh(a);
    case u_atanh:
      return std::atanh(a);
    default:
      return std::numeric_limits<double>::quiet_NaN();
  }
}

double apply_binary(int code, double a, double b) noexcept {
  switch (code) {
    case b_add:
      return a + b;
    case b_sub:
      return a - b;
    case b_mul:
      return a * b;
    case b_div:
      return a / b;
    case b_mod:
      return std::fmod(a, b);
    case b_pow:
      return std::pow(a, b);
    case b_lt:
      return truth(a < b);
    case b_le:
      return truth(a <= b);
    case b_gt:
      return truth(a > b);
    case b_ge:
      return truth(a >= b);
    case b_eq:
      return truth(a == b);
    case b_ne:
      return truth(a != b);
    case b_and:
      return truth(a == 1.0 && b == 1.0);
    case b_or:
      return truth(a == 1.0 || b == 1.0);
    case b_atan2:
      return std::atan2(a, b);
    case b_min:
      return std::fmin(a, b);
    case b_max:
      return std::fmax(a, b);
    default:
      return std::numeric_limits<double>::quiet_NaN();
  }
}

}  // namespace

std::uint32_t compile_function(std::string_view text, std::span<const std::string> names,
                               std::vector<double>& pool) {
  return Compiler(text, names, pool).run();
}

double eval_function(const double* code, std::uint32_t count, double x,
                     const double* vars) noexcept {
  double stack[k_max_function_depth + 1];
  std::size_t top = 0;
  for (std::uint32_t i = 0; i + 1 < count; i += 2) {
    const int op = static_cast<int>(code[i]);
    const double arg = code[i + 1];
    switch (op) {
      case op_const:
        stack[top++] = arg;
        break;
      case op_x:
        stack[top++] = x;
        break;
      case op_var:
        stack[top++] = vars != nullptr ? vars[static_cast<std::size_t>(arg)]
                                       : std::numeric_limits<double>::quiet_NaN();
        break;
      case op_unary:
        stack[top - 1] = apply_unary(static_cast<int>(arg), stack[top - 1]);
        break;
      case op_binary:
        --top;
        stack[top - 1] = apply_binary(static_cast<int>(arg), stack[top - 1], stack[top]);
        break;
      default:
        return std::numeric_limits<double>::quiet_NaN();
    }
  }
  return top == 1 ? stack[0] : std::numeric_limits<double>::quiet_NaN();
}

std::string function_names() {
  std::string out;
  for (const Named& f : k_unary_functions) {
    if (!out.empty()) out += ", ";
    out += f.name;
  }
  for (const Named& f : k_binary_functions) {
    out += ", ";
    out += f.name;
  }
  return out;
}

}  // namespace fuzzy::detail
