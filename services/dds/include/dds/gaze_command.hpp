// gridgaze/gaze_command at the DDS edge: a gaze decision (thesis 6.3) as the command the head
// follows, with the ranked candidates behind it, so that a developer sees why the head looks
// where it looks.
#pragma once

#include <cstdint>

#include "dds/sample.hpp"
#include "dds/topics.hpp"
#include "gaze/active_gaze_control.hpp"

namespace gridgaze::dds {

// The head behaviour as the IDL names it (several of libgaze's share one).
gridgaze_HeadBehavior toDds(gaze::HeadBehavior behavior);
// The decision of robot `who` on the map of `sourceTime`; at most 64 candidates, best first.
Sample<gridgaze_GazeCommand> toDds(const gaze::GazeDecision& decision, RobotId who,
                                   double sourceTime, std::uint32_t sequenceNumber);

}  // namespace gridgaze::dds
