#pragma once
#include <string>

#include "quicksand/framework.hpp"

namespace quicksand::cli {

/// The type named "FAMILY.NAME" (family as its schema folder: contact, probe, source, ...);
/// throws ConfigError with a did-you-mean for an unknown family or name.
const RegisteredType& find_type(const Framework& framework, const std::string& dotted);

}  // namespace quicksand::cli
