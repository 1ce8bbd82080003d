// The two things every gridgaze service does the same way: take its input samples (count each,
// refuse what dds::validate rejects under its reason, hand on the rest) and run its main()
// (usage errors and refused parameter files exit 2, anything else thrown exits 1).
#pragma once

#include <string>

#include "dds/convert.hpp"
#include "dds/reader.hpp"
#include "service/status.hpp"

namespace gridgaze::service {

// Takes every pending sample of `reader`; `use(dds::Sample<T>&)` gets each valid one (it may
// move it). Notices of an instance's end are skipped: they carry no data to count.
template <class Reader, class Use>
void takeValidated(Reader& reader, StatusReporter& status, Use&& use) {
  // Samples whose key named another robot or team, dropped by the reader's key filter before
  // Cyclone stored them (dds::Reader): counted here, so that a flood shows in the status.
  for (std::uint64_t n = reader.newForeignSamples(); n > 0; --n) {
    status.received();
    status.rejected("foreign_key", "a sample keyed to another robot or team");
  }
  for (auto& received : reader.take()) {
    if (!received.valid()) {
      continue;
    }
    status.received();
    if (const dds::Validation bad = dds::validate(*received.sample)) {
      status.rejected(std::string(bad->reason), bad->detail);
      continue;
    }
    use(received.sample);
  }
}

// main() of a service: blocks the stop signals, then commandLineMain (--help and --version on
// stdout with 0, 2 for a UsageError or grid::ParameterError, 1 for any other exception).
int serviceMain(const char* program, int argc, char** argv, int (*run)(int, char**));

}  // namespace gridgaze::service
