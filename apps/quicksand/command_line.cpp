#include "command_line.hpp"

#include <fmt/format.h>

#include <iostream>

namespace quicksand::cli {

namespace po = boost::program_options;

std::optional<po::variables_map> parse_arguments(const std::vector<std::string>& args,
                                                 const po::options_description& options,
                                                 const std::string& positional, int count) {
  po::options_description all;
  all.add(options);
  po::positional_options_description positions;
  if (!positional.empty()) {
    po::options_description hidden;
    if (count == 1)
      hidden.add_options()(positional.c_str(), po::value<std::string>());
    else
      hidden.add_options()(positional.c_str(), po::value<std::vector<std::string>>());
    all.add(hidden);
    positions.add(positional.c_str(), count);
  }
  po::variables_map vm;
  po::store(po::command_line_parser(args).options(all).positional(positions).run(), vm);
  if (vm.count("help")) {
    std::cout << options;
    return std::nullopt;
  }
  return vm;
}

std::optional<std::uint64_t> count_option(const po::variables_map& vm, const std::string& name, std::uint64_t least,
                                          std::uint64_t most) {
  if (!vm.count(name)) return std::nullopt;
  const auto& text = vm[name].as<std::string>();
  const bool digits = !text.empty() && text.size() <= 19 && text.find_first_not_of("0123456789") == std::string::npos;
  const std::uint64_t value = digits ? std::stoull(text) : 0;
  if (!digits || value < least || value > most)
    throw po::error(fmt::format("--{} {}: expected a whole number from {} to {}", name,
                                text.size() > 40 ? text.substr(0, 40) + "..." : text, least, most));
  return value;
}

std::vector<std::string> set_values(const po::variables_map& vm) {
  return vm.count("set") ? vm["set"].as<std::vector<std::string>>() : std::vector<std::string>{};
}

}  // namespace quicksand::cli
