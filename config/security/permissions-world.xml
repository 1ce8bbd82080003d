<?xml version="1.0" encoding="UTF-8"?>
<!--
  Permissions of team @TEAM@'s world simulator (gridgaze-world, robot 0). It legitimately
  publishes every robot's percepts, robot_state and ball (the stand-in for each robot's own
  perception) and reads every robot's gaze command (it moves the simulated heads); its own
  status goes to gridgaze/team@TEAM@/robot0. It reads no maps and no shares.
-->
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="team@TEAM@_world">
      <subject_name>@SUBJECT@</subject_name>
      <validity><not_before>@NOT_BEFORE@</not_before><not_after>@NOT_AFTER@</not_after></validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>230</max></id_range></domains>
        <publish>
          <topics>
            <topic>gridgaze/percepts</topic>
            <topic>gridgaze/robot_state</topic>
            <topic>gridgaze/ball</topic>
            <topic>gridgaze/status</topic>
            <topic>gridgaze/param_reply</topic>
          </topics>
          <partitions><partition>gridgaze/team@TEAM@/robot*</partition></partitions>
        </publish>
        <subscribe>
          <topics>
            <topic>gridgaze/gaze_command</topic>
            <topic>gridgaze/param_request</topic>
          </topics>
          <partitions><partition>gridgaze/team@TEAM@/robot*</partition></partitions>
        </subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
