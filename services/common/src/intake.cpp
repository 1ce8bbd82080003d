#include "service/intake.hpp"

#include <exception>
#include <iostream>

#include "dds/shutdown.hpp"
#include "grid/yaml_parameters.hpp"
#include "service/options.hpp"

namespace gridgaze::service {

int serviceMain(const char* program, int argc, char** argv, int (*run)(int, char**)) {
  try {
    // Before any participant exists, so that no Cyclone thread takes SIGINT/SIGTERM: the
    // ServiceHost's own thread turns them into a clean stop.
    dds::blockStopSignals();
    return run(argc, argv);
  } catch (const UsageError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const grid::ParameterError& e) {
    std::cerr << program << ": refused parameters:\n" << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << program << ": " << e.what() << "\n";
    return 1;
  }
}

}  // namespace gridgaze::service
