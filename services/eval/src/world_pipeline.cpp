#include "eval/world_pipeline.hpp"

namespace eval {

pipeline::MappingInputs mappingInputsOf(const world::RobotFrame& frame,
                                        std::span<const team::TeamShare> shares) {
  pipeline::MappingInputs in;
  in.robot = frame.state;
  in.camera = frame.perceived ? &frame.camera : nullptr;
  in.ball = frame.ballModel;
  in.shares = shares;
  return in;
}

void commandHead(world::World& world, std::size_t robot, const pipeline::RobotStepOutputs& out) {
  if (out.gaze && out.gaze->decision != nullptr) {
    world.setGazeCommand(robot,
                         world::GazeCommand::headAngles(out.gaze->head.pan, out.gaze->head.tilt));
  }
}

namespace {
std::size_t perceivingRobots(const world::World& world, int team) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < world.robotCount(); ++i) {
    n += world.robot(i).team == team && world.robot(i).perceive ? 1 : 0;
  }
  return n;
}
}  // namespace

PipelineTeam::PipelineTeam(const world::World& world, int team,
                           const pipeline::MappingStageParameters& mapping,
                           const pipeline::GazeStageParameters& gaze)
    : exchange_(perceivingRobots(world, team)) {
  for (std::size_t i = 0; i < world.robotCount(); ++i) {
    const world::RobotInfo& info = world.robot(i);
    if (info.team != team || !info.perceive) {
      continue;
    }
    Member& m = members_.emplace_back();
    m.index = i;
    m.pipeline = std::make_unique<pipeline::RobotPipeline>(
        mapping, gaze,
        pipeline::RobotIdentity{static_cast<std::uint16_t>(info.team),
                                static_cast<std::uint16_t>(info.id)});
  }
}

void PipelineTeam::step(world::World& world) {
  for (std::size_t k = 0; k < members_.size(); ++k) {
    Member& m = members_[k];
    m.last = m.pipeline->step(mappingInputsOf(world.frame(m.index), exchange_.inbox(k)));
    if (m.last.mapping.share != nullptr) {
      exchange_.send(k, *m.last.mapping.share);
      m.bytes += m.last.mapping.share->wireSize();
    }
    commandHead(world, m.index, m.last);
  }
}

}  // namespace eval
