#pragma once

#include <cstddef>
#include <string_view>
#include <vector>

namespace fuzzy {

class Engine;

/// Input values given by name, in any order (command lines, CSV headers, keyword
/// arguments): maps each name to its index in the engine's input order, and reports
/// the mistakes every front end must report, in the same words. The values themselves
/// stay with the caller.
class NamedInputs {
 public:
  explicit NamedInputs(const Engine& engine);

  /// Marks input `name` as given; returns its index.
  /// @throws Error "unknown input 'n' (inputs: a, b)" or "input 'n' given more than once".
  std::size_t claim(std::string_view name);
  /// Whether input `index` has been claimed.
  [[nodiscard]] bool given(std::size_t index) const noexcept {
    return index < given_.size() && given_[index];
  }
  /// @throws Error "missing input 'a'" or "missing inputs 'a', 'b'" when an input has
  /// not been claimed.
  void require_all() const;

 private:
  const Engine* engine_;
  std::vector<bool> given_;
};

}  // namespace fuzzy
