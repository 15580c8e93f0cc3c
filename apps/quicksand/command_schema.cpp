#include <boost/program_options.hpp>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "commands.hpp"
#include "editor_schema.hpp"
#include "command_line.hpp"
#include "exit_codes.hpp"
#include "logging.hpp"
#include "quicksand/config/case_validator.hpp"
#include "quicksand/framework.hpp"
#include "type_lookup.hpp"

namespace quicksand::cli_schemas {
std::string_view schema(std::string_view key);  // embedded by quicksand_embed_schemas()
}

namespace quicksand::cli {

namespace fs = std::filesystem;
namespace po = boost::program_options;

namespace {
void dump_all(const Framework& framework, const fs::path& dir) {
  fs::create_directories(dir);
  std::ofstream(dir / "case.schema.json") << editor_case_schema(framework.registry()).dump(2) << "\n";
  std::ofstream(dir / "study.schema.json") << nlohmann::json::parse(cli_schemas::schema("study")).dump(2) << "\n";
  for (const auto* t : framework.registry().all()) {
    const fs::path folder = dir / std::string(traits(t->family).schema_folder);
    fs::create_directories(folder);
    std::ofstream(folder / (t->name + ".schema.json")) << t->schema.dump(2) << "\n";
  }
  std::cout << "wrote " << framework.registry().all().size() + 2 << " schemas under " << dir.string() << "\n";
}
}  // namespace

int schema_command(const std::vector<std::string>& args) {
  po::options_description opts(
      "usage: quicksand schema [FAMILY.NAME] [--editor] [--dump DIR]\n\n"
      "Prints the JSON Schema of a case (default) or of a registered type, or writes them all\n"
      "under DIR. For editors, --editor prints (and --dump writes as DIR/case.schema.json) the\n"
      "whole case schema with every model's parameters: each model slot a choice on its \"type\"\n"
      "among the loaded plugins' types (draft-07; point VS Code's json.schemas at it).\n\noptions");
  opts.add_options()("help,h", "show this help")(
      "editor", "print the case schema with every registered type's parameters, for editors")(
      "dump", po::value<std::string>(),
      "write the editor case schema, the study schema and every type's schema under DIR");
  return guarded([&] {
    const auto parsed = parse_arguments(args, opts, "what", 1);
    if (!parsed) return static_cast<int>(exit_ok);
    const auto& vm = *parsed;
    log_to_console(false);
    Framework framework;
    framework.load_default_plugins();
    if (vm.count("dump")) {
      dump_all(framework, vm["dump"].as<std::string>());
    } else if (vm.count("editor")) {
      std::cout << editor_case_schema(framework.registry()).dump(2) << "\n";
    } else if (vm.count("what")) {
      std::cout << find_type(framework, vm["what"].as<std::string>()).schema.dump(2) << "\n";
    } else {
      std::cout << case_schema().dump(2) << "\n";
    }
    return static_cast<int>(exit_ok);
  });
}

}  // namespace quicksand::cli
