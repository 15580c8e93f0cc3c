#pragma once
#include <string_view>

namespace quicksand {

/// Release version of this Quicksand, "major.minor.patch".
std::string_view version();
/// `git describe` of the source tree it was built from ("unknown" outside git).
std::string_view source_revision();

}  // namespace quicksand
