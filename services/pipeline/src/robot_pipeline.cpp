#include "pipeline/robot_pipeline.hpp"

namespace pipeline {

std::optional<GazeInputs> gazeInputsOf(const MappingOutputs& mapping) {
  if (mapping.frame.status == grid::FrameStatus::Rejected || mapping.gaze == nullptr) {
    return std::nullopt;
  }
  return GazeInputs{*mapping.obstacleMap, mapping.obstacleValues, mapping.gaze};
}

RobotPipeline::RobotPipeline(const MappingStageParameters& mapping, const GazeStageParameters& gaze,
                             RobotIdentity identity)
    : mapping_(mapping, identity), gaze_(gaze, identity) {}

RobotStepOutputs RobotPipeline::step(const MappingInputs& inputs) {
  RobotStepOutputs out;
  out.mapping = mapping_.step(inputs);
  if (const std::optional<GazeInputs> gazeInputs = gazeInputsOf(out.mapping)) {
    out.gaze = gaze_.step(*gazeInputs);
  }
  return out;
}

std::span<const team::TeamShare> ShareExchange::inbox(std::size_t index) {
  delivering_.at(index).clear();
  std::swap(delivering_[index], inboxes_[index]);
  return delivering_[index];
}

void ShareExchange::send(std::size_t index, const team::TeamShare& share) {
  for (std::size_t j = 0; j < inboxes_.size(); ++j) {
    if (j != index) {
      inboxes_[j].push_back(share);
    }
  }
}

}  // namespace pipeline
