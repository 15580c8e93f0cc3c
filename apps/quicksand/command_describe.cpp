#include <fmt/format.h>

#include <boost/program_options.hpp>
#include <iostream>

#include "commands.hpp"
#include "command_line.hpp"
#include "exit_codes.hpp"
#include "logging.hpp"
#include "quicksand/config/case_validator.hpp"
#include "quicksand/framework.hpp"
#include "schema_table.hpp"
#include "type_lookup.hpp"

namespace quicksand::cli_schemas {
std::string_view schema(std::string_view key);  // embedded by quicksand_embed_schemas()
}

namespace quicksand::cli {

namespace po = boost::program_options;

namespace {

void describe_type(const RegisteredType& t, bool markdown) {
  const auto family = traits(t.family).schema_folder;
  if (markdown) {
    std::cout << fmt::format("### `{}.{}`\n\n{}\n\nPlugin `{}` {}.", family, t.name,
                             t.schema.value("description", t.summary), t.plugin->name, t.plugin->version);
    for (const auto& c : t.citations) std::cout << " Reference: " << c << ".";
    std::cout << "\n\n" << parameter_markdown(t.schema) << "\n";
    return;
  }
  std::cout << fmt::format("{}.{}: {}\n  {}\n  plugin \"{}\" {} ({})\n", family, t.name, traits(t.family).noun,
                           t.schema.value("description", t.summary), t.plugin->name, t.plugin->version,
                           t.plugin->library_path);
  for (const auto& c : t.citations) std::cout << "  reference: " << c << "\n";
  std::cout << "\nparameters:\n" << parameter_text(t.schema);
}

}  // namespace

int describe_command(const std::vector<std::string>& args) {
  po::options_description opts(
      "usage: quicksand describe FAMILY.NAME | case | study | --all\n\n"
      "The parameters of a registered type (or of the case or study file itself): defaults, units, ranges and\n"
      "descriptions, read from its JSON Schema.\n\noptions");
  opts.add_options()("help,h", "show this help")("all", "describe every registered type")(
      "markdown", "write Markdown (for docs/)");
  return guarded([&] {
    const auto parsed = parse_arguments(args, opts, "what", 1);
    if (!parsed) return static_cast<int>(exit_ok);
    const auto& vm = *parsed;
    const bool markdown = vm.count("markdown") > 0;
    if (vm.count("what") && vm["what"].as<std::string>() == "case") {
      std::cout << (markdown ? parameter_markdown(case_schema()) : "case file:\n" + parameter_text(case_schema()));
      return static_cast<int>(exit_ok);
    }
    if (vm.count("what") && vm["what"].as<std::string>() == "study") {
      const auto schema = nlohmann::json::parse(cli_schemas::schema("study"));
      std::cout << (markdown ? parameter_markdown(schema) : "study file:\n" + parameter_text(schema));
      return static_cast<int>(exit_ok);
    }
    log_to_console(false);
    Framework framework;
    framework.load_default_plugins();
    if (vm.count("all")) {
      for (const auto* t : framework.registry().all()) describe_type(*t, markdown);
      return static_cast<int>(exit_ok);
    }
    if (!vm.count("what")) throw po::error("name a type: quicksand describe FAMILY.NAME (see quicksand plugins)");
    describe_type(find_type(framework, vm["what"].as<std::string>()), markdown);
    return static_cast<int>(exit_ok);
  });
}

}  // namespace quicksand::cli
