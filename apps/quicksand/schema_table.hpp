#pragma once
#include <string>

#include <nlohmann/json.hpp>

namespace quicksand::cli {

/// The parameters a schema declares, as aligned text: key, default, units, allowed, description.
std::string parameter_text(const nlohmann::json& schema);
/// The same as a Markdown table.
std::string parameter_markdown(const nlohmann::json& schema);

}  // namespace quicksand::cli
