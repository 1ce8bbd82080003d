// Team map sharing over DDS (thesis 8.1), the transport half: the conversion between
// team::TeamShare and gridgaze::TeamShare, and TeamShareReader, which takes the team's shares,
// checks who wrote each, validates it and follows each teammate's presence on the topic. What is
// in a share (decoding, fusion) is the MappingStage's business (services/pipeline).
#pragma once

#include <cstdint>
#include <map>
#include <vector>

#include "dds/participant.hpp"
#include "dds/reader.hpp"
#include "dds/sample.hpp"
#include "service/status.hpp"
#include "team/share_codec.hpp"

namespace gridgaze::service {

// Field for field (team::TeamShare mirrors the IDL; the encoding travels as its number so
// that the decoder, not the conversion, refuses one it does not know).
team::TeamShare fromDds(const gridgaze_TeamShare& sample);
dds::Sample<gridgaze_TeamShare> toDds(const team::TeamShare& share);

// What arrived on gridgaze/team_share since the robot's last frame, for pipeline::MappingInputs.
struct TeamIntake {
  std::vector<team::TeamShare> shares;  // teammates' shares, in arrival order
  std::vector<std::uint16_t> lost;      // teammates whose share writer is gone
  void clear() {
    shares.clear();
    lost.clear();
  }
};

// The team's team_share reader. A teammate counts as gone when its share instance reports "no
// writers" (the process died and its lease of about a second ran out, or it stopped cleanly).
// A share counts only when its writer sits in the partition of the robot the share names
// (topics.hpp: each robot writes its share in its own partition, which DDS Security grants to
// that robot's certificate alone); any other is refused as team_share_impostor, so a robot
// cannot put its map into the team's under a teammate's number.
class TeamShareReader {
 public:
  explicit TeamShareReader(dds::Participant& participant);

  dds_entity_t condition() const { return reader_.dataCondition(); }
  // Takes every pending sample into `intake`; counts each teammate's share in `status`
  // (received; rejected with the validation's reason). The robot's own share is skipped.
  void take(TeamIntake& intake, StatusReporter& status);

 private:
  // The robot whose partition the writer `publication` is in: 0 when that is no single robot
  // partition of the team, -1 when the writer is unknown (no longer matched and never seen).
  int writerRobot(dds_instance_handle_t publication);

  dds::Reader<gridgaze_TeamShare> reader_;
  dds::RobotId self_;
  std::map<dds_instance_handle_t, int> writerRobots_;  // publication handle → writerRobot
};

}  // namespace gridgaze::service
