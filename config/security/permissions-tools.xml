<?xml version="1.0" encoding="UTF-8"?>
<!--
  Permissions of team @TEAM@'s tools (gridgaze-inspect, gridgaze-param, the gridgaze-team
  launcher): they read everything of the team and write only parameter requests.
-->
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="team@TEAM@_tools">
      <subject_name>@SUBJECT@</subject_name>
      <validity><not_before>@NOT_BEFORE@</not_before><not_after>@NOT_AFTER@</not_after></validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>230</max></id_range></domains>
        <publish>
          <topics><topic>gridgaze/param_request</topic></topics>
          <partitions><partition>gridgaze/team@TEAM@/robot*</partition></partitions>
        </publish>
        <subscribe>
          <topics><topic>gridgaze/*</topic></topics>
          <partitions><partition>gridgaze/team@TEAM@/robot*</partition></partitions>
        </subscribe>
        <subscribe>
          <topics>
            <topic>rt/team@TEAM@/robot*/map</topic>
            <topic>rt/team@TEAM@/robot*/plan</topic>
            <topic>rt/tf</topic>
          </topics>
          <partitions><partition></partition></partitions>
        </subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
