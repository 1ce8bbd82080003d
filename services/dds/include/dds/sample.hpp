// Sample<T>: one idlc-generated C struct owned by value, whose sequences and strings are freed
// with the type's descriptor when it goes (dds_sample_free), and helpers that fill those
// members with memory Cyclone may free (dds_alloc). Move-only: a deep copy would need the
// serialiser, and nothing in the services needs one.
#pragma once

#include <dds/dds.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <new>
#include <span>
#include <string_view>
#include <type_traits>
#include <utility>

#include "dds/types.hpp"

namespace gridgaze::dds {

template <IdlType T>
class Sample {
 public:
  Sample() : value_{} {}
  ~Sample() { clear(); }
  Sample(Sample&& other) noexcept : value_(other.value_) { other.value_ = T{}; }
  Sample& operator=(Sample&& other) noexcept {
    if (this != &other) {
      clear();
      value_ = other.value_;
      other.value_ = T{};
    }
    return *this;
  }
  Sample(const Sample&) = delete;
  Sample& operator=(const Sample&) = delete;

  T& operator*() { return value_; }
  const T& operator*() const { return value_; }
  T* operator->() { return &value_; }
  const T* operator->() const { return &value_; }
  T* get() { return &value_; }
  const T* get() const { return &value_; }

  // Frees what the members own and zeroes the struct.
  void clear() {
    dds_sample_free(&value_, &DdsType<T>::descriptor(), DDS_FREE_CONTENTS);
    value_ = T{};
  }

 private:
  static_assert(std::is_trivially_copyable_v<T>, "idlc generates plain C structs");
  T value_;
};

// Frees what a generated sequence owns (the buffer when _release says so) and leaves it empty.
template <class Seq>
void releaseSequence(Seq& seq) {
  if (seq._release && seq._buffer != nullptr) {
    dds_free(seq._buffer);
  }
  seq._buffer = nullptr;
  seq._maximum = 0;
  seq._length = 0;
  seq._release = false;
}

// Replaces the contents of a generated sequence (any dds_sequence_* of trivially copyable
// elements) with a copy of `values`, in memory from dds_alloc so that dds_sample_free and
// Cyclone's deserialiser may free or grow it.
template <class Seq, class E>
void assignSequence(Seq& seq, std::span<const E> values) {
  using Element = std::remove_pointer_t<decltype(seq._buffer)>;
  static_assert(std::is_trivially_copyable_v<Element>);
  static_assert(sizeof(Element) == sizeof(E) && std::is_convertible_v<E, Element>);
  releaseSequence(seq);
  if (values.empty()) {
    return;
  }
  void* memory = dds_alloc(values.size_bytes());
  if (memory == nullptr) {
    throw std::bad_alloc();
  }
  std::memcpy(memory, values.data(), values.size_bytes());
  seq._buffer = static_cast<Element*>(memory);
  seq._maximum = static_cast<std::uint32_t>(values.size());
  seq._length = seq._maximum;
  seq._release = true;
}

// Gives a sequence `length` zeroed elements to fill in place.
template <class Seq>
auto resizeSequence(Seq& seq, std::uint32_t length) {
  using Element = std::remove_pointer_t<decltype(seq._buffer)>;
  releaseSequence(seq);
  if (length > 0) {
    void* memory = dds_alloc(sizeof(Element) * length);
    if (memory == nullptr) {
      throw std::bad_alloc();
    }
    std::memset(memory, 0, sizeof(Element) * length);
    seq._buffer = static_cast<Element*>(memory);
    seq._maximum = length;
    seq._length = length;
    seq._release = true;
  }
  return std::span<Element>(seq._buffer, seq._length);
}

// The elements of a generated sequence as a span.
template <class Seq>
auto elements(const Seq& seq) {
  using Element = std::remove_pointer_t<decltype(seq._buffer)>;
  return std::span<const Element>(seq._buffer, seq._buffer == nullptr ? 0 : seq._length);
}

// The stored value of an enum member, read as the integer it is on the wire. A C enum in C++
// may only hold its enumerators' range; reading another value through the enum type is
// undefined (UBSan's enum check), and a sample built by hand can hold one. Validation and
// printing read enums through this.
template <class E>
requires std::is_enum_v<E> std::uint32_t enumValue(const E& member) {
  static_assert(sizeof(E) == sizeof(std::uint32_t), "IDL enums are 32 bits in C");
  std::uint32_t value = 0;
  std::memcpy(&value, &member, sizeof value);
  return value;
}
// Stores any 32-bit value into an enum member (for tests of malformed samples).
template <class E>
requires std::is_enum_v<E>
void setEnumValue(E& member, std::uint32_t value) {
  static_assert(sizeof(E) == sizeof(std::uint32_t), "IDL enums are 32 bits in C");
  std::memcpy(&member, &value, sizeof value);
}

// Sets an unbounded string member (char*), freeing the old one.
void assignString(char*& member, std::string_view value);

// Copies into a bounded string member (char[N + 1]), cutting at N characters.
template <std::size_t N>
void assignString(char (&member)[N], std::string_view value) {
  const std::size_t n = std::min(value.size(), N - 1);
  std::memcpy(member, value.data(), n);
  member[n] = '\0';
}

// Reads a bounded string member, up to its terminator or its capacity, whichever comes first
// (a malformed sample may lack the terminator; this never reads past the array).
template <std::size_t N>
std::string_view stringOf(const char (&member)[N]) {
  return {member, strnlen(member, N)};
}
inline std::string_view stringOf(const char* member) {
  return member == nullptr ? std::string_view() : std::string_view(member);
}

}  // namespace gridgaze::dds
