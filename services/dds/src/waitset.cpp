#include "dds/waitset.hpp"

#include <algorithm>

#include "dds/error.hpp"
#include "dds/participant.hpp"

namespace gridgaze::dds {

WaitSet::WaitSet(const Participant& participant)
    : waitset_(check(dds_create_waitset(participant.handle()), "dds_create_waitset")) {}

void WaitSet::attach(dds_entity_t entity, dds_attach_t tag) {
  check(dds_waitset_attach(waitset_.get(), entity, tag), "dds_waitset_attach");
  ++attached_;
}

void WaitSet::detach(dds_entity_t entity) {
  check(dds_waitset_detach(waitset_.get(), entity), "dds_waitset_detach");
  --attached_;
}

std::vector<dds_attach_t> WaitSet::wait(std::chrono::nanoseconds timeout) {
  std::vector<dds_attach_t> triggered(std::max<std::size_t>(attached_, 1));
  const dds_return_t n = check(
      dds_waitset_wait(waitset_.get(), triggered.data(), triggered.size(),
                       static_cast<dds_duration_t>(std::max<std::int64_t>(timeout.count(), 0))),
      "dds_waitset_wait");
  triggered.resize(std::min(static_cast<std::size_t>(n), triggered.size()));
  return triggered;
}

GuardCondition::GuardCondition(const Participant& participant)
    : condition_(
          check(dds_create_guardcondition(participant.handle()), "dds_create_guardcondition")) {}

void GuardCondition::trigger() {
  check(dds_set_guardcondition(condition_.get(), true), "dds_set_guardcondition");
}

void GuardCondition::reset() {
  check(dds_set_guardcondition(condition_.get(), false), "dds_set_guardcondition");
}

bool GuardCondition::triggered() const {
  bool value = false;
  check(dds_read_guardcondition(condition_.get(), &value), "dds_read_guardcondition");
  return value;
}

}  // namespace gridgaze::dds
