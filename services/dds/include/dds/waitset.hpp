// Blocking waits of a service loop: a WaitSet wakes when a reader's data condition, a reader's
// status (liveliness, matches) or a GuardCondition triggers, or when its timeout passes. No
// polling loops; a GuardCondition is how another thread (or a signal handler's helper) asks
// a loop to stop.
//
//   WaitSet waitset(participant);
//   GuardCondition stop(participant);
//   waitset.attach(percepts.dataCondition(), kPercepts);
//   waitset.attach(stop.handle(), kStop);
//   for (;;) {
//     for (dds_attach_t tag : waitset.wait(std::chrono::milliseconds(100))) { ... }
//   }
#pragma once

#include <dds/dds.h>

#include <chrono>
#include <vector>

#include "dds/entity.hpp"

namespace gridgaze::dds {

class Participant;

class WaitSet {
 public:
  explicit WaitSet(const Participant& participant);

  // Wakes wait() while `entity` is triggered: a read condition while it has matching samples,
  // a reader or writer while one of its enabled statuses is set, a guard condition while it
  // is set. `tag` is what wait() returns for it. Attach entities of the waitset's participant.
  void attach(dds_entity_t entity, dds_attach_t tag);
  void detach(dds_entity_t entity);

  // The tags of the triggered entities; empty when the timeout passed first.
  std::vector<dds_attach_t> wait(std::chrono::nanoseconds timeout);

  dds_entity_t handle() const { return waitset_.get(); }

 private:
  Entity waitset_;
  std::size_t attached_ = 0;
};

class GuardCondition {
 public:
  explicit GuardCondition(const Participant& participant);

  // Sets the condition: every waitset it is attached to wakes, now or at its next wait, until
  // reset() (thread-safe; Cyclone's calls are).
  void trigger();
  void reset();
  bool triggered() const;

  dds_entity_t handle() const { return condition_.get(); }

 private:
  Entity condition_;
};

}  // namespace gridgaze::dds
