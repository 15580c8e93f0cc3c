#include "exit_codes.hpp"

#include "quicksand/parallel/communicator.hpp"

#include <boost/program_options/errors.hpp>
#include <iostream>

#include "quicksand/errors.hpp"

namespace quicksand::cli {

int guarded(const std::function<int()>& body) {
  try {
    return body();
  } catch (const ConfigError& e) {
    std::cerr << e.what();
    return exit_config;
  } catch (const PluginError& e) {
    std::cerr << "plugin error: " << e.what() << "\n";
    return exit_plugin;
  } catch (const boost::program_options::error& e) {
    std::cerr << "usage error: " << e.what() << "\n  see --help\n";
    return exit_usage;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return exit_failure;
  }
}

void stop_every_rank(int code) {
  const auto world = parallel::Communicator::world();
  if (world.distributed()) world.abort(code);
}

}  // namespace quicksand::cli
