#pragma once

#include <map>
#include <string>

#include <fuzzy/engine_spec.hpp>

namespace fuzzy {

/// The scalar type of the generated code's inputs, outputs and arithmetic.
enum class CodegenType {
  double_,  ///< `double` throughout: the same arithmetic as `Engine::evaluate`
  float_,   ///< `float` (not generated yet: `generate_c` refuses it)
};

/// How `generate_c` names and types what it writes.
struct CodegenOptions {
  /// The prefix of every public name (`NAME_evaluate`, `NAME_N_IN`, the files
  /// `NAME.h` and `NAME.c`): a C identifier. Empty: the rulebase's name with every
  /// character that cannot appear in an identifier replaced by `_`.
  std::string name;
  CodegenType type = CodegenType::double_;
};

/// Writes the rulebase `spec` as standalone C99: returns the files, name -> contents
/// (`NAME.h` and `NAME.c`). The header declares
/// `void NAME_evaluate(const double in[NAME_N_IN], double out[NAME_N_OUT])` and named
/// constants for the order and ranges of the inputs and outputs; the source needs only
/// `<math.h>`, uses no heap, no recursion and no mutable global, and states its
/// worst-case stack in a comment. Where the rulebase uses what is generated, the function
/// computes what `Engine::evaluate(inputs, outputs)` computes, bit for bit (docs/codegen.md
/// lists what is generated and how that is tested).
/// @throws Error when `spec` is invalid (as `validate`) or uses a construct that is not
///   generated yet; the message starts with the JSON pointer of the construct and names it
///   (`/outputs/0/terms/1: codegen: centroid of the gaussian term 'hi', not piecewise linear
///   (adaptive quadrature) is not generated yet (docs/codegen.md)`).
[[nodiscard]] std::map<std::string, std::string> generate_c(const EngineSpec& spec,
                                                            const CodegenOptions& options = {});

}  // namespace fuzzy
