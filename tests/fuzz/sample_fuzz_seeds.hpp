// Seeds of the sample validation fuzz target: one valid sample of every incoming type (a Grid and a
// GazeFeed in each encoding their cells travel in, and a GazeFeed without team coverage),
// serialised by Cyclone (XCDR1, native byte order) and prefixed with the target's two selector
// bytes (type, byte order). Shared by the seed writer of the clang build and the g++ replay.
#pragma once

#include <dds/dds.h>
#include <dds/ddsi/ddsi_cdrstream.h>
#include <dds/ddsi/q_protocol.h>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "dds/convert.hpp"
#include "dds/gaze_feed.hpp"
#include "dds/sample.hpp"
#include "grid/map_object.hpp"
#include "pipeline/gaze_feed.hpp"

namespace gridgaze::dds::fuzz {

inline constexpr RobotId kSeedRobot{1, 2};

// The fuzz target's path for one input (sample_validation_fuzzer.cpp, which defines it): whether
// the sample came through deserialisation, validation and conversion, aborting on a broken
// invariant. The replay checks with it that every seed is accepted, so that no seed goes stale.
bool sampleAccepted(const std::uint8_t* data, std::size_t size);

template <IdlType T>
std::vector<std::uint8_t> seedOf(std::uint8_t type, const T& sample) {
  dds_ostream_t os;
  dds_ostream_init(&os, 0, CDR_ENC_VERSION_1);
  dds_stream_write(&os, reinterpret_cast<const char*>(&sample), DdsType<T>::descriptor().m_ops);
  std::vector<std::uint8_t> out;  // sized up front, see yamlSeed (GCC 12 -Warray-bounds)
  out.reserve(2 + os.m_index);
  out.push_back(type);
  out.push_back(DDSRT_ENDIAN == DDSRT_BIG_ENDIAN ? 1 : 0);
  out.insert(out.end(), os.m_buffer, os.m_buffer + os.m_index);
  dds_ostream_fini(&os);
  return out;
}

// A robot's gaze feed: a teammate with its own covariance and an opponent without, and a team
// coverage of 6 × 4 cells from 0 to 1 (empty without `coverage`); its obstacle map goes in with
// toDds.
inline pipeline::GazeFeed gazeFeedSeed(bool coverage) {
  pipeline::GazeFeed feed;
  feed.time = 2.0;
  feed.robot.time = 2.0;
  feed.robot.pose = {-1.0, 0.5, 0.3};
  feed.robot.localizationReliability = 0.8;
  feed.head = {0.2, 0.4, 0.01, 0.02, 0.1, -0.1};
  feed.ball.time = 1.9;
  feed.ball.position = {1.0, -0.5};
  feed.ball.velocity = {0.3, 0.0};
  feed.ball.validity = 0.7;
  pipeline::MapObjectState teammate{grid::makeGuid(grid::MapObjectKind::Teammate, 2), {}};
  teammate.model.position = {0.5, 1.0};
  teammate.model.size = {0.3, 0.3};
  teammate.model.confidence = 0.9;
  teammate.model.covariance = Eigen::Matrix2d{{0.04, 0.01}, {0.01, 0.09}};
  teammate.model.time = 1.8;
  pipeline::MapObjectState opponent{grid::makeGuid(grid::MapObjectKind::Opponent, 1), {}};
  opponent.model.position = {2.0, -1.5};
  opponent.model.orientation = 1.0;
  opponent.model.size = {0.4, 0.2};
  opponent.model.confidence = 0.5;
  opponent.model.uncertaintyStretch = {0.5, 1.5};
  opponent.model.time = 1.7;
  feed.objects = {teammate, opponent};
  if (coverage) {
    for (int i = 0; i < 24; ++i) {
      feed.teamCoverage.push_back(static_cast<float>(i) / 23.0F);
    }
  }
  return feed;
}

inline std::vector<std::pair<std::string, std::vector<std::uint8_t>>> sampleSeeds() {
  std::vector<std::pair<std::string, std::vector<std::uint8_t>>> seeds;
  {
    grid::CameraFrame frame;
    frame.time = 1.0;
    frame.head = {0.1, 0.5, 0.01, 0.01, 0.0, 0.0};
    frame.fieldOfView.corners.fill(Eigen::Vector2d::Zero());
    frame.scanlines.resize(3);
    seeds.emplace_back("percepts", seedOf(0, *toDds(frame, kSeedRobot, 1)));
  }
  seeds.emplace_back("robot_state", seedOf(1, toDds(grid::RobotState{}, kSeedRobot)));
  seeds.emplace_back("ball", seedOf(2, toDds(grid::BallModel{}, kSeedRobot)));
  const grid::GridMapBase geometry = grid::GridMapBase::covering({0, 0}, {1, 1}, 0.5);
  {
    const std::vector<float> cells{0.1F, 0.2F, 0.3F, 0.4F};
    seeds.emplace_back("grid",
                       seedOf(3, *toDds(gridgaze_GRID_OBSTACLE, geometry, cells, 1.0, kSeedRobot)));
    seeds.emplace_back("grid_uint8_zstd",
                       seedOf(3, *toDds(gridgaze_GRID_OCCUPANCY, geometry, cells, 1.0, kSeedRobot,
                                        gridgaze_GRID_ENCODING_UINT8_ZSTD)));
    seeds.emplace_back("grid_float32_zstd",
                       seedOf(3, *toDds(gridgaze_GRID_OBSTACLE, geometry, cells, 1.0, kSeedRobot,
                                        gridgaze_GRID_ENCODING_FLOAT32_ZSTD)));
    seeds.emplace_back("ros_map", seedOf(9, *toRosMap(geometry, cells, 1.0)));
  }
  {
    Sample<gridgaze_TeamShare> s;
    s->version = gridgaze_TEAM_SHARE_VERSION;
    s->team = kSeedRobot.team;
    s->robot = kSeedRobot.robot;
    s->localization_reliability = 0.5;
    s->width = 10;
    s->height = 10;
    s->resolution = 0.2;
    s->encoding = gridgaze_GRID_ENCODING_UINT8_ZSTD;
    s->ball.validity = 0.5F;  // a ball, so that the mutations reach its checks
    s->ball.covariance[0] = 0.01F;
    s->ball.covariance[2] = 0.01F;
    const std::vector<std::uint8_t> frame{0x28, 0xB5, 0x2F, 0xFD, 0, 0, 0, 0};
    assignSequence(s->payload, std::span<const std::uint8_t>(frame));
    seeds.emplace_back("team_share", seedOf(4, *s));
  }
  {
    Sample<gridgaze_GazeCommand> s;
    s->team = kSeedRobot.team;
    s->robot = kSeedRobot.robot;
    s->source_time = 1.0;
    s->behavior = gridgaze_HEAD_ENTROPY_GAZE;
    auto candidates = resizeSequence(s->candidates, 2);
    candidates[0].weight = 0.5;
    candidates[1].weight = 0.25;
    seeds.emplace_back("gaze_command", seedOf(5, *s));
  }
  {
    Sample<gridgaze_ParamRequest> s;
    s->team = kSeedRobot.team;
    s->robot = kSeedRobot.robot;
    assignString(s->requester, "fuzz");
    assignString(s->service, "mapper");
    assignString(s->name, "max-age");
    assignString(s->value, "1500");
    seeds.emplace_back("param_request", seedOf(6, *s));
  }
  {
    Sample<gridgaze_ParamReply> s;
    s->team = kSeedRobot.team;
    s->robot = kSeedRobot.robot;
    assignString(s->requester, "fuzz");
    assignString(s->service, "mapper");
    assignString(s->name, "max-age");
    s->accepted = true;
    assignString(s->value, "1500");
    seeds.emplace_back("param_reply", seedOf(7, *s));
  }
  {
    Sample<gridgaze_ServiceStatus> s;
    s->team = kSeedRobot.team;
    s->robot = kSeedRobot.robot;
    assignString(s->service, "mapper");
    s->source_time = 1.0;
    s->cycles = 10;
    s->cycle_time_min = 0.001;
    s->cycle_time_median = 0.002;
    s->cycle_time_max = 0.003;
    s->samples_received = 5;
    auto rejections = resizeSequence(s->rejections, 1);
    assignString(rejections[0].reason, "non_finite");
    rejections[0].count = 1;
    auto stats = resizeSequence(s->stats, 2);
    assignString(stats[0].name, "shares_sent");
    stats[0].value = 4;
    assignString(stats[1].name, "latency_us_median");
    stats[1].value = 900;
    seeds.emplace_back("status", seedOf(8, *s));
  }
  const std::pair<const char*, gridgaze_GridEncoding> coverages[] = {
      {"gaze_feed_uint8", gridgaze_GRID_ENCODING_UINT8},
      {"gaze_feed_float32", gridgaze_GRID_ENCODING_FLOAT32},
      {"gaze_feed_uint8_zstd", gridgaze_GRID_ENCODING_UINT8_ZSTD},
      {"gaze_feed_float32_zstd", gridgaze_GRID_ENCODING_FLOAT32_ZSTD}};
  // The feed's obstacle map: the 6 x 4 cells of its coverage, in the encoding of the coverage.
  const grid::GridMapBase feedGeometry = grid::GridMapBase::covering({0, 0}, {1.2, 0.8}, 0.2);
  std::vector<float> feedCells(feedGeometry.cellCount());
  for (std::size_t i = 0; i < feedCells.size(); ++i) {
    feedCells[i] = static_cast<float>(i) / static_cast<float>(feedCells.size());
  }
  for (const auto& [name, encoding] : coverages) {
    const auto map =
        toDds(gridgaze_GRID_OBSTACLE, feedGeometry, feedCells, 2.0, kSeedRobot, encoding);
    seeds.emplace_back(name, seedOf(10, *toDds(gazeFeedSeed(true), *map, kSeedRobot, encoding)));
  }
  const auto map = toDds(gridgaze_GRID_OBSTACLE, feedGeometry, feedCells, 2.0, kSeedRobot,
                         gridgaze_GRID_ENCODING_UINT8_ZSTD);
  seeds.emplace_back(
      "gaze_feed_no_coverage",
      seedOf(10, *toDds(gazeFeedSeed(false), *map, kSeedRobot, gridgaze_GRID_ENCODING_UINT8_ZSTD)));
  return seeds;
}

}  // namespace gridgaze::dds::fuzz
