<?xml version="1.0" encoding="UTF-8"?>
<!--
  DDS Security governance of a gridgaze team (signed by the team's permissions CA by
  services/security/make-team-certs). Every domain id a team may use (0..230: Cyclone 0.10 refuses larger ids in these documents)
  and every topic:
  - only participants with a certificate of the team's identity CA join (authentication),
    and only those the permissions document lets into the domain (join access control);
  - discovery and liveliness messages are encrypted: topic names, partitions and QoS of the
    team stay hidden from anyone outside it (without this, topic names travel in clear);
  - reads and writes are checked against each participant's permissions (topic + partition);
  - payloads are encrypted (nobody outside the team reads a share, a map or a percept), and
    submessages are signed with origin authentication, so that nobody can inject or replay a
    sample, heartbeat or acknack into the reliable protocol, not even a teammate posing as
    another writer.
  RTPS (whole-message) protection stays off: with discovery, liveliness and every user
  submessage already protected, it would add a second layer of crypto to every packet for the
  message headers only (measured cost in README.md, "Security").
-->
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains>
        <id_range><min>0</min><max>230</max></id_range>
      </domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>NONE</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>SIGN_WITH_ORIGIN_AUTHENTICATION</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
