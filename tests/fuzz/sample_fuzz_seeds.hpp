// Seeds of the sample validation fuzz target: one valid sample of every incoming type,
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
#include "dds/sample.hpp"

namespace gridgaze::dds::fuzz {

inline constexpr RobotId kSeedRobot{1, 2};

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
  return seeds;
}

}  // namespace gridgaze::dds::fuzz
