#include "dds/sample.hpp"

namespace gridgaze::dds {

void assignString(char*& member, std::string_view value) {
  auto* copy = static_cast<char*>(dds_alloc(value.size() + 1));
  if (copy == nullptr) {
    throw std::bad_alloc();
  }
  std::memcpy(copy, value.data(), value.size());
  copy[value.size()] = '\0';
  dds_free(member);
  member = copy;
}

}  // namespace gridgaze::dds
