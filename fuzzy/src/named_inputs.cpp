// NamedInputs: input values given by name, checked against an engine's inputs.

#include <fuzzy/named_inputs.hpp>

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include <support/text.hpp>

#include <fuzzy/engine.hpp>
#include <fuzzy/error.hpp>

namespace fuzzy {

NamedInputs::NamedInputs(const Engine& engine)
    : engine_(&engine), given_(engine.input_count(), false) {}

std::size_t NamedInputs::claim(std::string_view name) {
  const std::optional<std::size_t> index = engine_->input_index(name);
  if (!index || *index >= given_.size()) {
    throw Error("unknown input '" + std::string(name) +
                "' (inputs: " + fuzzynav::support::join(engine_->input_names()) + ")");
  }
  if (given_[*index]) throw Error("input '" + std::string(name) + "' given more than once");
  given_[*index] = true;
  return *index;
}

void NamedInputs::require_all() const {
  std::string missing;
  std::size_t count = 0;
  for (std::size_t i = 0; i < given_.size(); ++i) {
    if (given_[i]) continue;
    missing += (count++ == 0 ? "'" : ", '") + engine_->spec().inputs[i].name + "'";
  }
  if (count != 0) throw Error((count == 1 ? "missing input " : "missing inputs ") + missing);
}

}  // namespace fuzzy
