// Seed inputs for the share decoder's fuzz target: valid shares of realistic maps in both
// encodings and both input modes, plus a few refused ones (foreign, bomb, no checksum), so that
// the fuzzer starts from frames that get deep into the decoder.
#pragma once

#include <zstd.h>

#include <string>
#include <utility>
#include <vector>

#include "share_fuzz_input.hpp"
#include "synthetic_world.hpp"

namespace team::fuzz {

inline std::vector<std::uint8_t> rawFrame(const std::vector<std::uint8_t>& content, bool checksum) {
  ZSTD_CCtx* context = ZSTD_createCCtx();
  ZSTD_CCtx_setParameter(context, ZSTD_c_checksumFlag, checksum ? 1 : 0);
  std::vector<std::uint8_t> out(ZSTD_compressBound(content.size()));
  const std::size_t n =
      ZSTD_compress2(context, out.data(), out.size(), content.data(), content.size());
  ZSTD_freeCCtx(context);
  out.resize(ZSTD_isError(n) != 0U ? 0 : n);
  return out;
}

// (name, input) pairs.
inline std::vector<std::pair<std::string, std::vector<std::uint8_t>>> seedInputs() {
  std::vector<std::pair<std::string, std::vector<std::uint8_t>>> seeds;
  const grid::ObstacleGridMap realistic = testing::realisticMap();
  const grid::ObstacleGridMap other = testing::realisticMap({1.5, -0.5}, 3.1);
  const grid::ObstacleGridMap empty(receiverMap());
  ShareSender sender;
  sender.team = 1;
  sender.robot = 2;
  sender.sourceTime = 10.0;
  sender.pose = {-1.5, 0.3, 0.0};
  sender.localizationReliability = 0.9;
  grid::BallModel ball;  // the sender's ball travels in the header (validity, age, covariance)
  ball.time = 9.8;
  ball.position = {0.4, -0.6};
  ball.velocity = {0.5, 0.1};
  ball.covariance << 0.004, 0.001, 0.001, 0.009;
  ball.validity = 0.9;
  sender.ball = ball;
  for (const bool fine : {false, true}) {
    ShareEncoder encoder(fine ? ShareEncoding::Uint8Zstd : ShareEncoding::Levels11Zstd);
    const std::string e = fine ? "uint8" : "levels11";
    const TeamShare a = encoder.encode(realistic, 4, sender);
    const TeamShare b = encoder.encode(other, 4, sender);
    const TeamShare c = encoder.encode(empty, 4, sender);
    seeds.emplace_back("payload-realistic-" + e, fuzzInputWithPayload(a.payload, fine));
    seeds.emplace_back("payload-other-" + e, fuzzInputWithPayload(b.payload, fine));
    seeds.emplace_back("payload-empty-" + e, fuzzInputWithPayload(c.payload, fine));
    seeds.emplace_back("header-realistic-" + e, fuzzInputWithHeader(a));
    seeds.emplace_back("header-factor8-" + e,
                       fuzzInputWithHeader(encoder.encode(realistic, 8, sender)));
  }
  ShareEncoder encoder;
  TeamShare foreign = encoder.encode(realistic, 4, sender);
  foreign.team = 2;
  seeds.emplace_back("header-foreign-team", fuzzInputWithHeader(foreign));
  TeamShare unreliable = encoder.encode(realistic, 4, sender);
  unreliable.localizationReliability = 0.1;
  seeds.emplace_back("header-unreliable", fuzzInputWithHeader(unreliable));
  TeamShare badBall = encoder.encode(realistic, 4, sender);
  badBall.ball.covariance[1] = 0.5F;  // not positive definite: refused as invalid_ball
  seeds.emplace_back("header-ball-not-positive-definite", fuzzInputWithHeader(badBall));
  seeds.emplace_back(
      "payload-bomb",
      fuzzInputWithPayload(rawFrame(std::vector<std::uint8_t>(999000, 5), true), false));
  seeds.emplace_back(
      "payload-no-checksum",
      fuzzInputWithPayload(rawFrame(std::vector<std::uint8_t>(999, 5), false), false));
  return seeds;
}

}  // namespace team::fuzz
