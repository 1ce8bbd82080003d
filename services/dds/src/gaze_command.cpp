#include "dds/gaze_command.hpp"

#include <algorithm>

namespace gridgaze::dds {

gridgaze_HeadBehavior toDds(gaze::HeadBehavior behavior) {
  switch (behavior) {
    case gaze::HeadBehavior::ActiveGaze:
      return gridgaze_HEAD_ENTROPY_GAZE;
    case gaze::HeadBehavior::LookAtBall:
    case gaze::HeadBehavior::BallTracking:
    case gaze::HeadBehavior::LookInFrontOf:
      return gridgaze_HEAD_LOOK_AT_BALL;
    case gaze::HeadBehavior::LookForBall:
      return gridgaze_HEAD_SEARCH_BALL;
    case gaze::HeadBehavior::LookAround:
      return gridgaze_HEAD_RELOCALIZE;
    default:
      return gridgaze_HEAD_HOLD;
  }
}

Sample<gridgaze_GazeCommand> toDds(const gaze::GazeDecision& decision, RobotId who,
                                   double sourceTime, std::uint32_t sequenceNumber) {
  Sample<gridgaze_GazeCommand> command;
  command->team = who.team;
  command->robot = who.robot;
  command->source_time = sourceTime;
  command->sequence_number = sequenceNumber;
  command->behavior = toDds(decision.behavior);
  command->target = {decision.target.world.x(), decision.target.world.y()};
  command->pan = decision.target.angles.pan;
  command->tilt = decision.target.angles.tilt;
  const std::size_t n = std::min<std::size_t>(decision.candidates.size(), 64);
  auto candidates = resizeSequence(command->candidates, static_cast<std::uint32_t>(n));
  for (std::size_t i = 0; i < n; ++i) {
    const gaze::GazeCandidate& c = decision.candidates[i];
    candidates[i].target = {c.world.x(), c.world.y()};
    candidates[i].pan = c.angles.pan;
    candidates[i].tilt = c.angles.tilt;
    candidates[i].entropy = c.entropy;
    candidates[i].weight = c.weight;
    candidates[i].fove = c.fove;
  }
  return command;
}

}  // namespace gridgaze::dds
