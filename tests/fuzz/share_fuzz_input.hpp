// How the share decoder's fuzz target reads its input: fuzz bytes → a team::TeamShare as the
// DDS edge would hand it over (the sample's fields and its payload), and back for the seeds.
// Test code only: the services never serialise shares themselves, DDS does.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "grid/field_geometry.hpp"
#include "team/share_codec.hpp"

namespace team::fuzz {

// Byte 0 chooses the mode:
// - even: a valid header for the receiver below (robot 2 of team 1 at 10 s, 37 × 27 cells of
//   20 cm on the carpet), bit 1 picks 11 levels (0) or uint8 (1); bytes 1.. are the payload.
//   Most executions thus reach zstd and the cell checks instead of dying on the header.
//   The valid header carries a ball (validity 0.5, 0.1 s old, at (0.5, -0.5), rolling).
// - odd: bytes 1..130 are the header, little-endian in the IDL's field order (version, team,
//   robot, sequence, source time, pose x/y/θ, reliability, width, height, resolution,
//   origin x/y/θ, encoding, then the ball's nine floats: validity, age, position x/y, velocity
//   x/y, covariance xx/xy/yy; missing bytes read as 0); the rest is the payload.
inline constexpr std::size_t kHeaderSize = 130;
inline constexpr double kNow = 10.2;

inline const grid::GridMapBase& receiverMap() {
  static const grid::GridMapBase map = grid::FieldGeometry().carpetGrid(0.05);
  return map;
}

inline TeamShare validHeader(bool fine) {
  TeamShare s;
  s.version = kShareVersion;
  s.team = 1;
  s.robot = 2;
  s.sequenceNumber = 7;
  s.sourceTime = 10.0;
  s.pose = {-1.5, 0.3, 0.2};
  s.localizationReliability = 0.9;
  s.width = 37;
  s.height = 27;
  s.resolution = 0.2;
  s.origin = grid::Pose2::fromTransform(receiverMap().worldTmap());
  s.encoding =
      static_cast<std::uint32_t>(fine ? ShareEncoding::Uint8Zstd : ShareEncoding::Levels11Zstd);
  s.ball.validity = 0.5F;
  s.ball.age = 0.1F;
  s.ball.position = {0.5F, -0.5F};
  s.ball.velocity = {0.25F, 0.0F};
  s.ball.covariance = {0.01F, 0.0F, 0.01F};
  return s;
}

class Reader {
 public:
  Reader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  template <class T>
  T read() {
    unsigned char bytes[sizeof(T)] = {};
    for (std::size_t i = 0; i < sizeof(T) && at_ < size_; ++i) {
      bytes[i] = data_[at_++];
    }
    T value;
    std::memcpy(&value, bytes, sizeof(T));
    return value;
  }
  std::size_t position() const { return at_; }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t at_ = 0;
};

inline TeamShare shareFromFuzzInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) {
    return validHeader(false);
  }
  const std::uint8_t mode = data[0];
  TeamShare s;
  std::size_t payloadStart = 1;
  if ((mode & 1U) == 0) {
    s = validHeader((mode & 2U) != 0);
  } else {
    Reader r(data + 1, size - 1);
    s.version = r.read<std::uint16_t>();
    s.team = r.read<std::uint16_t>();
    s.robot = r.read<std::uint16_t>();
    s.sequenceNumber = r.read<std::uint32_t>();
    s.sourceTime = r.read<double>();
    s.pose.x = r.read<double>();
    s.pose.y = r.read<double>();
    s.pose.theta = r.read<double>();
    s.localizationReliability = r.read<double>();
    s.width = r.read<std::uint32_t>();
    s.height = r.read<std::uint32_t>();
    s.resolution = r.read<double>();
    s.origin.x = r.read<double>();
    s.origin.y = r.read<double>();
    s.origin.theta = r.read<double>();
    s.encoding = r.read<std::uint32_t>();
    s.ball.validity = r.read<float>();
    s.ball.age = r.read<float>();
    for (float& v : s.ball.position) {
      v = r.read<float>();
    }
    for (float& v : s.ball.velocity) {
      v = r.read<float>();
    }
    for (float& v : s.ball.covariance) {
      v = r.read<float>();
    }
    payloadStart = 1 + r.position();
  }
  if (payloadStart < size) {
    s.payload.assign(data + payloadStart, data + size);
  }
  return s;
}

template <class T>
void append(std::vector<std::uint8_t>& out, T value) {
  unsigned char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  for (const unsigned char b : bytes) {
    out.push_back(b);
  }
}

// The fuzz input that reads back as `s` in header mode (odd mode byte).
inline std::vector<std::uint8_t> fuzzInputWithHeader(const TeamShare& s) {
  // Sized up front: GCC 12 warns falsely (-Warray-bounds) about inserting into a vector built
  // from a one-element initialiser list.
  std::vector<std::uint8_t> out;
  out.reserve(1 + kHeaderSize + s.payload.size());
  out.push_back(1);
  append(out, s.version);
  append(out, s.team);
  append(out, s.robot);
  append(out, s.sequenceNumber);
  append(out, s.sourceTime);
  append(out, s.pose.x);
  append(out, s.pose.y);
  append(out, s.pose.theta);
  append(out, s.localizationReliability);
  append(out, s.width);
  append(out, s.height);
  append(out, s.resolution);
  append(out, s.origin.x);
  append(out, s.origin.y);
  append(out, s.origin.theta);
  append(out, s.encoding);
  append(out, s.ball.validity);
  append(out, s.ball.age);
  for (const float v : s.ball.position) {
    append(out, v);
  }
  for (const float v : s.ball.velocity) {
    append(out, v);
  }
  for (const float v : s.ball.covariance) {
    append(out, v);
  }
  out.insert(out.end(), s.payload.begin(), s.payload.end());
  return out;
}

// The fuzz input for `payload` under the valid header (even mode byte).
inline std::vector<std::uint8_t> fuzzInputWithPayload(const std::vector<std::uint8_t>& payload,
                                                      bool fine) {
  std::vector<std::uint8_t> out(1 + payload.size());
  out[0] = static_cast<std::uint8_t>(fine ? 2 : 0);
  std::copy(payload.begin(), payload.end(), out.begin() + 1);
  return out;
}

}  // namespace team::fuzz
