#pragma once
#include <boost/program_options.hpp>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace quicksand::cli {

/// Parses a subcommand's `args` against `options` (which must declare --help) plus positional
/// arguments called `positional` (`count` of them, -1 for any number; "" for none). Returns
/// nothing when --help was asked for, after printing `options`; throws
/// boost::program_options::error for a bad command line.
std::optional<boost::program_options::variables_map> parse_arguments(
    const std::vector<std::string>& args, const boost::program_options::options_description& options,
    const std::string& positional = "", int count = 1);

/// The whole number given to the string option `name` (nothing when absent). Throws
/// boost::program_options::error (a usage error, exit 1) unless it is decimal digits only (no
/// sign: boost would read "-1" as 2^64 - 1) with a value from `least` to `most`.
std::optional<std::uint64_t> count_option(const boost::program_options::variables_map& vm, const std::string& name,
                                          std::uint64_t least, std::uint64_t most);

/// The --set values given, in order.
std::vector<std::string> set_values(const boost::program_options::variables_map& vm);

}  // namespace quicksand::cli
