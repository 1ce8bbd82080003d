<?xml version="1.0" encoding="UTF-8"?>
<!--
  Permissions of robot @ROBOT@ of team @TEAM@ (its mapper and gaze share the identity). Rendered
  and signed by services/security/make-team-certs. A robot writes only its own robot's topics
  and its own share (in its own partition, which is how a receiver knows whose share it is:
  services/dds/include/dds/topics.hpp), reads only its own robot's topics and the shares of its
  teammates (team_share in every robot partition of the team); the percepts, state and ball of
  its partition come from the world simulator (permissions-world.xml).
-->
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="team@TEAM@_robot@ROBOT@">
      <subject_name>@SUBJECT@</subject_name>
      <validity><not_before>@NOT_BEFORE@</not_before><not_after>@NOT_AFTER@</not_after></validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>230</max></id_range></domains>
        <publish>
          <topics>
            <topic>gridgaze/obstacle_map</topic>
            <topic>gridgaze/occupancy_map</topic>
            <topic>gridgaze/entropy_map</topic>
            <topic>gridgaze/gaze_feed</topic>
            <topic>gridgaze/gaze_command</topic>
            <topic>gridgaze/param_reply</topic>
            <topic>gridgaze/status</topic>
            <topic>gridgaze/team_share</topic>
            <topic>gridgaze/path</topic>
          </topics>
          <partitions><partition>gridgaze/team@TEAM@/robot@ROBOT@</partition></partitions>
        </publish>
        <publish>
          <!-- ROS 2 uses the default partition (the empty name); the topic name is the robot's. -->
          <topics>
            <topic>rt/team@TEAM@/robot@ROBOT@/map</topic>
            <topic>rt/team@TEAM@/robot@ROBOT@/plan</topic>
            <!-- One rt/tf for all, as in ROS 2: permissions cannot tell whose frame a sample
                 carries (child_frame_id is data), so any robot may write any robot's frame. -->
            <topic>rt/tf</topic>
          </topics>
          <partitions><partition></partition></partitions>
        </publish>
        <subscribe>
          <topics><topic>gridgaze/*</topic></topics>
          <partitions><partition>gridgaze/team@TEAM@/robot@ROBOT@</partition></partitions>
        </subscribe>
        <subscribe>
          <topics><topic>gridgaze/team_share</topic></topics>
          <partitions><partition>gridgaze/team@TEAM@/robot*</partition></partitions>
        </subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
