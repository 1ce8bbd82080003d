// The one place where a robot's stages are chained (DESIGN.md: "the evaluation, the scenario
// tests and the demo chain the very same stages with the same chaining function"):
// MappingStage → GazeStage, the GazeStage fed exactly what the services carry between them on
// gridgaze/obstacle_map and gridgaze/gaze_feed. RobotPipeline runs the chain in one process;
// TeamInProcess carries the teammates' shares between pipelines as gridgaze/team_share does.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "pipeline/gaze_stage.hpp"
#include "pipeline/mapping_stage.hpp"

namespace pipeline {

// What the GazeStage is given after a MappingStage step: its ObstacleGridMap and its GazeFeed.
// None when the frame was refused (the mapper then publishes nothing, and the gaze waits).
std::optional<GazeInputs> gazeInputsOf(const MappingOutputs& mapping);

struct RobotStepOutputs {
  MappingOutputs mapping;
  std::optional<GazeOutputs> gaze;  // absent when the mapping refused the frame
};

// One robot: its MappingStage and its GazeStage, chained by gazeInputsOf.
class RobotPipeline {
 public:
  RobotPipeline(const MappingStageParameters& mapping, const GazeStageParameters& gaze,
                RobotIdentity identity);

  RobotStepOutputs step(const MappingInputs& inputs);

  MappingStage& mapping() { return mapping_; }
  const MappingStage& mapping() const { return mapping_; }
  GazeStage& gaze() { return gaze_; }
  const GazeStage& gaze() const { return gaze_; }
  RobotIdentity identity() const { return mapping_.identity(); }

 private:
  MappingStage mapping_;
  GazeStage gaze_;
};

// The team_share topic in one process: a share a robot sends reaches every teammate at its next
// step, never its sender. When it arrives does not matter: the MappingStage fuses a share at the
// first frame after its source time, over DDS as here.
class ShareExchange {
 public:
  explicit ShareExchange(std::size_t robots) : inboxes_(robots), delivering_(robots) {}

  // The shares that reached robot `index` since its last step (valid until its next call).
  std::span<const team::TeamShare> inbox(std::size_t index);
  // Robot `index` sent `share`.
  void send(std::size_t index, const team::TeamShare& share);

 private:
  std::vector<std::vector<team::TeamShare>> inboxes_;     // to be delivered next step
  std::vector<std::vector<team::TeamShare>> delivering_;  // handed out in this step
};

}  // namespace pipeline
