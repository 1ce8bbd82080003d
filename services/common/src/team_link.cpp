#include "service/team_link.hpp"

#include <algorithm>
#include <iterator>
#include <string>
#include <vector>

#include "dds/convert.hpp"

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
  share.ball.validity = s.ball.validity;
  share.ball.age = s.ball.age;
  std::copy(std::begin(s.ball.position), std::end(s.ball.position), share.ball.position.begin());
  std::copy(std::begin(s.ball.velocity), std::end(s.ball.velocity), share.ball.velocity.begin());
  std::copy(std::begin(s.ball.covariance), std::end(s.ball.covariance),
            share.ball.covariance.begin());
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
  s.ball.validity = share.ball.validity;
  s.ball.age = share.ball.age;
  std::copy(share.ball.position.begin(), share.ball.position.end(), std::begin(s.ball.position));
  std::copy(share.ball.velocity.begin(), share.ball.velocity.end(), std::begin(s.ball.velocity));
  std::copy(share.ball.covariance.begin(), share.ball.covariance.end(),
            std::begin(s.ball.covariance));
  gdds::assignSequence(s.payload, std::span<const std::uint8_t>(share.payload));
  return sample;
}

// ---- receiving -----------------------------------------------------------------------------

TeamShareReader::TeamShareReader(gdds::Participant& participant)
    : reader_(gdds::makeTeamReader<gdds::TopicId::TeamShare>(participant)),
      self_(participant.id()) {}

int TeamShareReader::writerRobot(dds_instance_handle_t publication) {
  if (const auto known = writerRobots_.find(publication); known != writerRobots_.end()) {
    return known->second;
  }
  const auto partitions = reader_.writerPartitions(publication);
  if (!partitions) {
    return -1;
  }
  int robot = 0;
  if (partitions->size() == 1) {
    robot = gdds::robotOfPartition(partitions->front(), self_.team).value_or(0);
  }
  // Handles are never reused; the bound only keeps writers of restarted teammates from piling up.
  constexpr std::size_t kMaxWriters = 64;
  if (writerRobots_.size() >= kMaxWriters) {
    writerRobots_.clear();
  }
  writerRobots_[publication] = robot;
  return robot;
}

void TeamShareReader::take(TeamIntake& intake, StatusReporter& status) {
  // More than this between two frames is no teammate's doing (a few robots at a few Hz): the
  // oldest go, so that a flood cannot grow the intake without bound.
  constexpr std::size_t kMaxIntake = 64;
  // Shares keyed to another team or to no robot number of a team, dropped by the reader's key
  // filter before Cyclone stored them (a flood of keys costs no memory), counted here.
  for (std::uint64_t n = reader_.newForeignSamples(); n > 0; --n) {
    status.received();
    status.rejected("team_share_foreign_key", "a share keyed to another team or to robot > " +
                                                  std::to_string(gdds::kMaxTeamRobots));
  }
  for (auto& received : reader_.take()) {
    const gridgaze_TeamShare& s = *received.sample;
    const int writer = writerRobot(received.info.publication_handle);
    if (!received.valid()) {
      // The instance's end: no writer of that teammate is left (lease expired, or it stopped),
      // unless a writer outside the teammate's partition disposed of it.
      const bool impostor = writer > -1 && writer != s.robot;
      if (s.robot != self_.robot && !impostor &&
          received.info.instance_state != DDS_ALIVE_INSTANCE_STATE) {
        intake.lost.push_back(s.robot);
      }
      continue;
    }
    if (s.robot == self_.robot && writer == self_.robot) {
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
    if (intake.shares.size() >= kMaxIntake) {
      intake.shares.erase(intake.shares.begin());
      status.rejected("team_share_backlog",
                      "more shares arrived between two frames than a team sends");
    }
    intake.shares.push_back(fromDds(s));
  }
}

}  // namespace gridgaze::service
