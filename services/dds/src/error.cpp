#include "dds/error.hpp"

namespace gridgaze::dds {

Error::Error(std::string_view operation, dds_return_t code)
    : std::runtime_error(std::string(operation) + ": " + dds_strretcode(code)),
      code_(code),
      function_(operation.substr(0, operation.find(' '))) {}

}  // namespace gridgaze::dds
