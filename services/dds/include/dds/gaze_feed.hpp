// gridgaze/gaze_feed at the DDS edge: the frame's ObstacleGridMap and pipeline::GazeFeed (what
// the GazeStage needs from the MappingStage) to and from gridgaze::GazeFeed, and the validation
// that refuses a malformed sample, with a reason, before any of it reaches the gaze. The map's
// values are read with gridValues(sample.obstacle_map, values) (convert.hpp).
#pragma once

#include "dds/convert.hpp"
#include "dds/sample.hpp"
#include "pipeline/gaze_feed.hpp"

namespace gridgaze::dds {

// The feed of robot `who` with the frame's ObstacleGridMap sample (copied in as it is). The team
// coverage travels in `coverageEncoding`, any of a grid's (grid_codec.hpp): UINT8 has an error
// <= 1/510 in a factor, FLOAT32 none.
Sample<gridgaze_GazeFeed> toDds(const pipeline::GazeFeed& feed, const gridgaze_Grid& obstacleMap,
                                RobotId who, gridgaze_GridEncoding coverageEncoding);
Validation validate(const gridgaze_GazeFeed& sample);
// A validated sample into `feed`, reusing its buffers; the rejection when its team coverage
// cannot be read (a corrupt zstd frame, factors out of [0, 1]).
Validation fromDds(const gridgaze_GazeFeed& sample, pipeline::GazeFeed& feed);

}  // namespace gridgaze::dds
