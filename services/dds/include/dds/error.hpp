// Errors of the Cyclone DDS C API as C++ exceptions: every dds_* return code is checked, and a
// failure carries the operation that failed and Cyclone's own text for the code.
#pragma once

#include <dds/dds.h>

#include <stdexcept>
#include <string>
#include <string_view>

namespace gridgaze::dds {

class Error : public std::runtime_error {
 public:
  Error(std::string_view operation, dds_return_t code);
  // The DDS_RETCODE_* value (negative), e.g. DDS_RETCODE_TIMEOUT.
  dds_return_t code() const { return code_; }
  // The C function that failed, without what it was called on ("dds_write", "dds_take").
  const std::string& function() const { return function_; }

 private:
  dds_return_t code_;
  std::string function_;
};

// Throws Error when rc is negative; returns rc (counts, handles) otherwise.
inline dds_return_t check(dds_return_t rc, std::string_view operation) {
  if (rc < 0) {
    throw Error(operation, rc);
  }
  return rc;
}

}  // namespace gridgaze::dds
