// The idlc-generated C types of gridgaze (idl/*.idl) and, for each, its topic descriptor, so
// that the templates of this layer find the descriptor from the type alone.
#pragma once

#include <dds/dds.h>

#include "ball.h"
#include "gaze.h"
#include "gaze_feed.h"
#include "grid.h"
#include "param.h"
#include "path.h"
#include "percepts.h"
#include "robot_state.h"
#include "ros_map.h"
#include "ros_tf.h"
#include "status.h"
#include "team_share.h"

namespace gridgaze::dds {

// DdsType<T>::descriptor() is the generated T_desc; only top-level (topic) types have one.
template <class T>
struct DdsType;

#define GRIDGAZE_DDS_TYPE(T)                                               \
  template <>                                                              \
  struct DdsType<T> {                                                      \
    static const dds_topic_descriptor_t& descriptor() { return T##_desc; } \
  }

GRIDGAZE_DDS_TYPE(gridgaze_Percepts);
GRIDGAZE_DDS_TYPE(gridgaze_RobotState);
GRIDGAZE_DDS_TYPE(gridgaze_BallModel);
GRIDGAZE_DDS_TYPE(gridgaze_Grid);
GRIDGAZE_DDS_TYPE(gridgaze_TeamShare);
GRIDGAZE_DDS_TYPE(gridgaze_GazeCommand);
GRIDGAZE_DDS_TYPE(gridgaze_GazeFeed);
GRIDGAZE_DDS_TYPE(gridgaze_ParamRequest);
GRIDGAZE_DDS_TYPE(gridgaze_ParamReply);
GRIDGAZE_DDS_TYPE(gridgaze_ServiceStatus);
GRIDGAZE_DDS_TYPE(nav_msgs_msg_dds__OccupancyGrid_);
GRIDGAZE_DDS_TYPE(gridgaze_Path);
GRIDGAZE_DDS_TYPE(nav_msgs_msg_dds__Path_);
GRIDGAZE_DDS_TYPE(tf2_msgs_msg_dds__TFMessage_);

#undef GRIDGAZE_DDS_TYPE

template <class T>
concept IdlType = requires {
  DdsType<T>::descriptor();
};

// Types keyed by (team, robot): every gridgaze type, not the ROS map.
template <class T>
concept RobotKeyed = IdlType<T> && requires(const T& sample) {
  sample.team;
  sample.robot;
};

}  // namespace gridgaze::dds
