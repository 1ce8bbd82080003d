<?xml version="1.0" encoding="UTF-8"?>
<!--
  Cyclone DDS configuration for a gridgaze team across hosts (issue 17 item 6): each robot is a
  host on one LAN (WiFi in the league; a bridge of network namespaces in tests/services and
  `services/run-team --hosts`). Use with CYCLONEDDS_URI=file://<absolute path of this file>.
  Cyclone expands ${VAR} in its configuration:
  - GRIDGAZE_DDS_INTERFACE: the robot's network interface, by name (required: with no interface
    named, Cyclone would pick one itself and may pick the wrong one). E.g. wlan0, or gg17-v1.
  - GRIDGAZE_DDS_LOSS: per mille of this process's outgoing packets dropped
    (Internal/Test/XmitLossiness, Cyclone's fault injection; netem is not available here);
    default 0.
  AllowMulticast spdp: participants find each other by multicast on the LAN (no peer list to
  keep), data goes unicast to the readers that asked for it. It is what Cyclone chooses itself on
  WiFi: there multicast frames go at the lowest rate and without link-layer retries, and a
  sample sent to the group reaches every robot, whoever reads it. Measured on the test's bridge
  (3 robots): 11 kB/s per robot after discovery; with AllowMulticast true 4.6 kB/s (the
  liveliness and share traffic once to the group instead of once per teammate).
  Internal/MaxSampleSize 9 MiB: as in cyclonedds-loopback.xml, a sample announced larger than the
  largest legitimate one is dropped at its first fragment, before anything is buffered.
  MaxMessageSize and FragmentSize stay at Cyclone's defaults (14720 B, 1344 B): under a WiFi
  MTU (DDS-NOTES.md).
-->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="${GRIDGAZE_DDS_INTERFACE}" priority="default" multicast="true"/>
      </Interfaces>
      <AllowMulticast>spdp</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>40</MaxAutoParticipantIndex>
    </Discovery>
    <Internal>
      <MaxSampleSize>9MiB</MaxSampleSize>
      <Test>
        <XmitLossiness>${GRIDGAZE_DDS_LOSS:-0}</XmitLossiness>
      </Test>
    </Internal>
  </Domain>
</CycloneDDS>
