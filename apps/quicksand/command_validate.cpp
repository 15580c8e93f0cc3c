#include <boost/program_options.hpp>
#include <iostream>

#include "case_session.hpp"
#include "commands.hpp"
#include "command_line.hpp"
#include "exit_codes.hpp"
#include "logging.hpp"

namespace quicksand::cli {

namespace po = boost::program_options;

int validate_command(const std::vector<std::string>& args) {
  po::options_description opts("usage: quicksand validate CASE.json [options]\n\n"
                               "Checks a case as `run` would, without running it or writing anything.\n\noptions");
  opts.add_options()("help,h", "show this help")("set", po::value<std::vector<std::string>>()->composing(),
                                                 "override a value: /json/pointer=VALUE; repeatable")(
      "print", "print the resolved case (every default filled in)")(
      "from", po::value<std::string>(), "check the case as a stage started from this checkpoint, as `run --from` would")(
      "reset", po::value<std::vector<std::string>>()->composing(),
      "with --from: 'rotation' or 'shear', as for `run --from`; repeatable");
  return guarded([&] {
    const auto parsed = parse_arguments(args, opts, "case", 1);
    if (!parsed) return static_cast<int>(exit_ok);
    const auto& vm = *parsed;
    if (!vm.count("case")) throw po::error("missing the case file: quicksand validate CASE.json");
    log_to_console(false);
    const auto sets = set_values(vm);
    Framework framework;
    const std::string file = vm["case"].as<std::string>();
    StageOptions stage;
    if (vm.count("from")) stage.checkpoint = vm["from"].as<std::string>();
    if (vm.count("reset")) stage.resets = vm["reset"].as<std::vector<std::string>>();
    if (stage.checkpoint.empty() && !stage.resets.empty()) throw po::error("--reset needs --from");
    CaseSession session = open_case(framework, file, sets, {}, stage);
    if (vm.count("print")) std::cout << session.validated.resolved.dump(2) << "\n";
    const auto& t = session.loop->time_steps();
    std::cout << file << " is valid: " << session.validated.models.size() << " models, "
              << session.loop->state().particles.size() << " particles, DEM step " << t.dem << " s, "
              << t.fluid_steps * t.substeps << " DEM steps\n";
    return static_cast<int>(exit_ok);
  });
}

}  // namespace quicksand::cli
