// Robots of the simulated world running the deployed pipeline (pipeline::RobotPipeline) in one
// process, chained as the services chain them: a world frame becomes the MappingStage's inputs
// as gridgaze-world's samples become them at gridgaze-mapper (percepts only when perceived,
// ball, pose estimate), the shares travel as on gridgaze/team_share (ShareExchange), and the
// GazeStage's head angles drive the simulated head as a gridgaze/gaze_command does.
#pragma once

#include <cstddef>
#include <memory>
#include <span>
#include <vector>

#include "pipeline/robot_pipeline.hpp"
#include "world/world.hpp"

namespace eval {

// The MappingStage's inputs of one world frame.
pipeline::MappingInputs mappingInputsOf(const world::RobotFrame& frame,
                                        std::span<const team::TeamShare> shares = {});
// The head command of a step (none when the frame was refused: the head keeps its last one).
void commandHead(world::World& world, std::size_t robot, const pipeline::RobotStepOutputs& out);

// The perceiving robots of one team, each with its RobotPipeline, sharing maps when their
// mapping parameters say so.
class PipelineTeam {
 public:
  PipelineTeam(const world::World& world, int team, const pipeline::MappingStageParameters& mapping,
               const pipeline::GazeStageParameters& gaze);

  // One frame of the world (already stepped) through every robot's pipeline; the head commands
  // go back into `world` for its next step.
  void step(world::World& world);

  std::size_t size() const { return members_.size(); }
  pipeline::RobotPipeline& pipeline(std::size_t member) { return *members_[member].pipeline; }
  const pipeline::RobotPipeline& pipeline(std::size_t member) const {
    return *members_[member].pipeline;
  }
  std::size_t worldIndex(std::size_t member) const { return members_[member].index; }
  const pipeline::RobotStepOutputs& last(std::size_t member) const { return members_[member].last; }
  std::uint64_t bytesSent(std::size_t member) const { return members_[member].bytes; }

 private:
  struct Member {
    std::size_t index = 0;  // in the World
    std::unique_ptr<pipeline::RobotPipeline> pipeline;
    pipeline::RobotStepOutputs last;
    std::uint64_t bytes = 0;
  };
  std::vector<Member> members_;
  pipeline::ShareExchange exchange_;
};

}  // namespace eval
