// Ownership of one Cyclone entity handle (participant, topic, reader, writer, waitset,
// condition, publisher, subscriber): deleted with its owner, moved but never copied.
#pragma once

#include <dds/dds.h>

#include <utility>

namespace gridgaze::dds {

class Entity {
 public:
  Entity() = default;
  // Takes ownership of a valid handle (callers check creation results before wrapping them).
  explicit Entity(dds_entity_t handle) : handle_(handle) {}
  ~Entity() { reset(); }
  Entity(Entity&& other) noexcept : handle_(std::exchange(other.handle_, 0)) {}
  Entity& operator=(Entity&& other) noexcept {
    if (this != &other) {
      reset();
      handle_ = std::exchange(other.handle_, 0);
    }
    return *this;
  }
  Entity(const Entity&) = delete;
  Entity& operator=(const Entity&) = delete;

  dds_entity_t get() const { return handle_; }
  explicit operator bool() const { return handle_ > 0; }

  // Deletes the entity and its children. Deleting a participant deletes everything created in
  // it, so a child deleted afterwards answers "already deleted"; a destructor cannot report
  // anything useful, hence the return code is ignored here on purpose.
  void reset() {
    if (handle_ > 0) {
      (void)dds_delete(handle_);
    }
    handle_ = 0;
  }
  // Gives up ownership without deleting (used when a parent's deletion takes care of it).
  dds_entity_t release() { return std::exchange(handle_, 0); }

 private:
  dds_entity_t handle_ = 0;
};

}  // namespace gridgaze::dds
