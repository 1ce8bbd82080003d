#include "service/intake.hpp"

#include "dds/shutdown.hpp"
#include "service/command_line.hpp"

namespace gridgaze::service {

int serviceMain(const char* program, int argc, char** argv, int (*run)(int, char**)) {
  // Before any participant exists, so that no Cyclone thread takes SIGINT/SIGTERM: the
  // ServiceHost's own thread turns them into a clean stop.
  dds::blockStopSignals();
  return commandLineMain(program, argc, argv, run);
}

}  // namespace gridgaze::service
