#include "quicksand/version.hpp"

namespace quicksand {

std::string_view version() { return QUICKSAND_VERSION; }

}  // namespace quicksand
