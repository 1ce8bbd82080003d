// Team map sharing over DDS (thesis 8.1): the conversion between team::TeamShare and the DDS
// type gridgaze::TeamShare, and the two halves a service uses — TeamShareSender (the mapper
// publishes its down-sampled, compressed ObstacleGridMap within the bandwidth budget) and
// TeamShareReceiver (mapper and gaze take the team's shares, validate, decode and fuse them,
// and follow each teammate's presence on the topic).
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "dds/participant.hpp"
#include "dds/reader.hpp"
#include "dds/sample.hpp"
#include "dds/writer.hpp"
#include "grid/map_object.hpp"
#include "grid/mapping_parameters.hpp"
#include "grid/maps.hpp"
#include "service/status.hpp"
#include "team/bandwidth.hpp"
#include "team/share_codec.hpp"
#include "team/team_fusion.hpp"
#include "team/team_parameters.hpp"

namespace gridgaze::service {

// Field for field (team::TeamShare mirrors the IDL; the encoding travels as its number so
// that the decoder, not the conversion, refuses one it does not know).
team::TeamShare fromDds(const gridgaze_TeamShare& sample);
dds::Sample<gridgaze_TeamShare> toDds(const team::TeamShare& share);

// Loads a team.yaml (all keys of team::teamParameterTable, all or nothing) into `parameters`.
void loadTeamParameters(team::TeamParameters& parameters, const std::string& path);
// Loads the "mapping" section of a mapping.yaml (table 6.1, as the mapper does) into
// `parameters`: the gaze takes the teammate keys of its FusionSettings from there.
void loadMappingParameters(grid::MappingParameters& parameters, const std::string& path);

// The sending half: encoder, bandwidth controller and the team_share writer of one robot.
class TeamShareSender {
 public:
  TeamShareSender(dds::Participant& participant, const team::TeamParameters& parameters,
                  const grid::GridMapBase& map);

  // Publishes a share of `map` (the robot's own ObstacleGridMap, never the OccupancyGridMap,
  // which holds the teammates' shares and would echo them) when the bandwidth plan makes one
  // due at sender.sourceTime. Returns whether it sent.
  bool maybeSend(const grid::ObstacleGridMap& map, const team::ShareSender& sender);
  // Takes changed parameters (live): the plan restarts, the encoder keeps its sequence.
  void reconfigure(const team::TeamParameters& parameters);

  double bytesPerSecond(double now) const { return bandwidth_.bytesPerSecond(now); }
  std::uint64_t sharesSent() const { return sent_; }
  std::size_t lastShareBytes() const { return lastBytes_; }
  int lastFactor() const { return lastFactor_; }

 private:
  dds::Writer<gridgaze_TeamShare> writer_;
  grid::GridMapBase map_;
  team::ShareEncoder encoder_;
  team::BandwidthController bandwidth_;
  std::uint64_t sent_ = 0;
  std::size_t lastBytes_ = 0;
  int lastFactor_ = 0;
};

// The receiving half: the team's team_share reader and a TeamFusion. A teammate whose writer
// is gone (its instance reported "no writers": the process died and its lease of about a
// second ran out, or it stopped cleanly) is marked not alive in the fusion, so that what it
// contributed ages out; its next share marks it alive again.
// A share counts only when its writer sits in the partition of the robot the share names
// (topics.hpp: each robot writes its share in its own partition, which DDS Security grants to
// that robot's certificate alone); any other is refused as team_share_impostor, so a robot
// cannot put its map into the team's under a teammate's number.
class TeamShareReceiver {
 public:
  TeamShareReceiver(dds::Participant& participant, const team::FusionSettings& settings,
                    const grid::GridMapBase& map);

  dds_entity_t condition() const { return reader_.dataCondition(); }
  // Takes every pending share and fuses it into `list` at the receiver's time `now`. Counts
  // each sample in `status` (received; rejected with the validation's or the fusion's reason).
  // Returns the number of shares whose grid or pose was fused.
  int take(double now, grid::DynamicMapObjectList& list, StatusReporter& status);
  // Before each frame: weights at `now`, expired teammates removed. A clock that jumped back by
  // more than a second (the world restarted) forgets every teammate first: their shares are
  // stamped in a time base that no longer holds.
  int refresh(double now, grid::DynamicMapObjectList& list);
  // New settings (live parameters): the fusion restarts, teammates return with their next share.
  void reconfigure(const team::FusionSettings& settings, grid::DynamicMapObjectList& list);

  const team::TeamFusion& fusion() const { return *fusion_; }
  int teammatesAlive() const;
  std::uint64_t livelinessLosses() const { return losses_; }

 private:
  void forgetAll(grid::DynamicMapObjectList& list);
  // The robot whose partition the writer `publication` is in: 0 when that is no single robot
  // partition of the team, -1 when the writer is unknown (no longer matched and never seen).
  int writerRobot(dds_instance_handle_t publication);

  dds::Reader<gridgaze_TeamShare> reader_;
  std::uint16_t team_;
  std::map<dds_instance_handle_t, int> writerRobots_;  // publication handle → writerRobot
  grid::GridMapBase map_;
  std::unique_ptr<team::TeamFusion> fusion_;  // replaced on reconfigure (not assignable)
  std::map<std::uint16_t, bool> present_;     // teammate → its writer is there
  std::uint64_t losses_ = 0;
  double lastNow_ = 0.0;
};

}  // namespace gridgaze::service
