#pragma once
#include <boost/program_options.hpp>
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

/// The --set values given, in order.
std::vector<std::string> set_values(const boost::program_options::variables_map& vm);

}  // namespace quicksand::cli
