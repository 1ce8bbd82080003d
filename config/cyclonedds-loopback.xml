<?xml version="1.0" encoding="UTF-8"?>
<!--
  Cyclone DDS configuration that confines a gridgaze team to this machine (DDS-NOTES.md).
  Use with CYCLONEDDS_URI=file://<absolute path of this file>; every service honours it.
  - lo is not multicast-capable, so discovery runs over unicast to the peer 127.0.0.1.
  - Domain id="any": the domain id is chosen when the participant is created (tests give each
    test its own id so that parallel runs never see each other).
  - MaxAutoParticipantIndex: a world + 3 x (mapper, gaze) + tools is more than the default 9
    participants; each index is a unicast port pair, Cyclone probes all of them for peers.
  - Internal/MaxSampleSize: Cyclone drops a sample whose announced size exceeds it at its first
    fragment, before the defragmenter buffers anything (q_receive.c, drop_oversize), and refuses
    to send one (issue 17: one 50 MB Percepts sample cost a mapper 20 MB). The largest legitimate
    sample is a GazeFeed with two grids at the IDL bound (2 x 4 MiB, idl/grid.idl); 9 MiB leaves
    room for the rest. Below it, the IDL's sequence bounds refuse a sample on receipt.
  For a team across hosts, use another XML with the real interface; no code changes.
-->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="lo" priority="default" multicast="false"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>40</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="127.0.0.1"/>
      </Peers>
    </Discovery>
    <Internal>
      <MaxSampleSize>9MiB</MaxSampleSize>
    </Internal>
  </Domain>
</CycloneDDS>
