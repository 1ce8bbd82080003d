#include "service/team_link.hpp"

#include <string>
#include <vector>

#include "dds/convert.hpp"
#include "grid/yaml_parameters.hpp"

namespace gridgaze::service {

namespace gdds = gridgaze::dds;

team::TeamShare fromDds(const gridgaze_TeamShare& s) {
  team::TeamShare share;
  share.version = s.version;
  share.team = s.team;
  share.robot = s.robot;
  share.sequenceNumber = s.sequence_number;
  share.sourceTime = s.source_time;
  share.pose = {s.pose.x, s.pose.y, s.pose.theta};
  share.localizationReliability = s.localization_reliability;
  share.width = s.width;
  share.height = s.height;
  share.resolution = s.resolution;
  share.origin = {s.origin.x, s.origin.y, s.origin.theta};
  share.encoding = gdds::enumValue(s.encoding);
  const auto payload = gdds::elements(s.payload);
  share.payload.assign(payload.begin(), payload.end());
  return share;
}

gdds::Sample<gridgaze_TeamShare> toDds(const team::TeamShare& share) {
  gdds::Sample<gridgaze_TeamShare> sample;
  auto& s = *sample;
  s.version = share.version;
  s.team = share.team;
  s.robot = share.robot;
  s.sequence_number = share.sequenceNumber;
  s.source_time = share.sourceTime;
  s.pose = {share.pose.x, share.pose.y, share.pose.theta};
  s.localization_reliability = share.localizationReliability;
  s.width = share.width;
  s.height = share.height;
  s.resolution = share.resolution;
  s.origin = {share.origin.x, share.origin.y, share.origin.theta};
  gdds::setEnumValue(s.encoding, share.encoding);
  gdds::assignSequence(s.payload, std::span<const std::uint8_t>(share.payload));
  return sample;
}

void loadTeamParameters(team::TeamParameters& parameters, const std::string& path) {
  grid::ParameterTable table = team::teamParameterTable(parameters);
  grid::loadParameterFile(table, path);
}

void loadMappingParameters(grid::MappingParameters& parameters, const std::string& path) {
  grid::ParameterTable table = grid::mappingParameterTable(parameters);
  grid::loadParameterFile(table, path, "mapping");
}

// ---- sending -------------------------------------------------------------------------------

TeamShareSender::TeamShareSender(gdds::Participant& participant,
                                 const team::TeamParameters& parameters,
                                 const grid::GridMapBase& map)
    : writer_(gdds::makeWriter<gdds::TopicId::TeamShare>(participant)),
      map_(map),
      encoder_(parameters.shareFineQuantisation ? team::ShareEncoding::Uint8Zstd
                                                : team::ShareEncoding::Levels11Zstd,
               parameters.shareZstdLevel),
      bandwidth_(team::BandwidthSettings::from(parameters), map) {}

bool TeamShareSender::maybeSend(const grid::ObstacleGridMap& map, const team::ShareSender& sender) {
  const double now = sender.sourceTime;
  if (!bandwidth_.due(now)) {
    return false;
  }
  const team::SharePlan plan = bandwidth_.plan();
  const team::TeamShare share = encoder_.encode(map, plan.factor, sender);
  writer_.write(*toDds(share));
  bandwidth_.recordSent(now, plan.factor, share.wireSize());
  ++sent_;
  lastBytes_ = share.wireSize();
  lastFactor_ = plan.factor;
  return true;
}

void TeamShareSender::reconfigure(const team::TeamParameters& parameters) {
  bandwidth_ = team::BandwidthController(team::BandwidthSettings::from(parameters), map_);
}

// ---- receiving -----------------------------------------------------------------------------

TeamShareReceiver::TeamShareReceiver(gdds::Participant& participant,
                                     const team::FusionSettings& settings,
                                     const grid::GridMapBase& map)
    : reader_(gdds::makeTeamReader<gdds::TopicId::TeamShare>(participant)),
      team_(participant.id().team),
      map_(map),
      fusion_(std::make_unique<team::TeamFusion>(settings, map)) {}

int TeamShareReceiver::writerRobot(dds_instance_handle_t publication) {
  if (const auto known = writerRobots_.find(publication); known != writerRobots_.end()) {
    return known->second;
  }
  const auto partitions = reader_.writerPartitions(publication);
  if (!partitions) {
    return -1;
  }
  int robot = 0;
  if (partitions->size() == 1) {
    robot = gdds::robotOfPartition(partitions->front(), team_).value_or(0);
  }
  // Handles are never reused; the bound only keeps writers of restarted teammates from piling up.
  constexpr std::size_t kMaxWriters = 64;
  if (writerRobots_.size() >= kMaxWriters) {
    writerRobots_.clear();
  }
  writerRobots_[publication] = robot;
  return robot;
}

int TeamShareReceiver::take(double now, grid::DynamicMapObjectList& list, StatusReporter& status) {
  const std::uint16_t self = fusion_->settings().robot;
  int fused = 0;
  for (auto& received : reader_.take()) {
    const gridgaze_TeamShare& s = *received.sample;
    const int writer = writerRobot(received.info.publication_handle);
    if (!received.valid()) {
      // The instance's end: no writer of that teammate is left (lease expired, or it stopped),
      // unless a writer outside the teammate's partition disposed of it.
      const bool impostor = writer > -1 && writer != s.robot;
      if (s.robot != self && !impostor &&
          received.info.instance_state != DDS_ALIVE_INSTANCE_STATE) {
        bool& present = present_[s.robot];
        if (present) {
          ++losses_;
          fusion_->livelinessLost(s.robot);
        }
        present = false;
      }
      continue;
    }
    if (s.robot == self && writer == self) {
      continue;  // the own share, seen because the robot reads its whole team's partitions
    }
    status.received();
    if (writer < 0) {
      status.rejected("team_share_unknown_writer", "a share naming robot " +
                                                       std::to_string(s.robot) +
                                                       " from a writer that is no longer matched");
      continue;
    }
    if (writer != s.robot) {
      status.rejected("team_share_impostor",
                      "a share naming robot " + std::to_string(s.robot) + " from a writer " +
                          (writer == 0 ? std::string("outside the team's robot partitions")
                                       : "in robot " + std::to_string(writer) + "'s partition"));
      continue;
    }
    if (const gdds::Validation bad = gdds::validate(s)) {
      status.rejected("team_share_" + std::string(bad->reason), bad->detail);
      continue;
    }
    bool& present = present_[s.robot];
    if (!present) {
      fusion_->livelinessRegained(s.robot);  // a no-op for a teammate seen for the first time
      present = true;
    }
    const team::FusionResult result = fusion_->receive(fromDds(s), now, list);
    if (result.ok() || result.reason == team::RejectReason::UnreliableSender) {
      ++fused;
    }
    if (!result.ok()) {
      status.rejected(std::string("team_share_") + team::toString(result.reason), result.detail);
    }
  }
  return fused;
}

int TeamShareReceiver::refresh(double now, grid::DynamicMapObjectList& list) {
  if (now + 1.0 < lastNow_) {
    forgetAll(list);
  }
  lastNow_ = now;
  return fusion_->refresh(now, list);
}

void TeamShareReceiver::forgetAll(grid::DynamicMapObjectList& list) {
  for (const team::TeamFusion::TeammateView& mate : fusion_->teammates()) {
    fusion_->forget(mate.robot, list);
  }
}

void TeamShareReceiver::reconfigure(const team::FusionSettings& settings,
                                    grid::DynamicMapObjectList& list) {
  forgetAll(list);
  fusion_ = std::make_unique<team::TeamFusion>(settings, map_);
  for (auto& [robot, present] : present_) {
    if (!present) {
      fusion_->livelinessLost(robot);
    }
  }
}

int TeamShareReceiver::teammatesAlive() const {
  int n = 0;
  for (const auto& [robot, present] : present_) {
    n += present ? 1 : 0;
  }
  return n;
}

}  // namespace gridgaze::service
