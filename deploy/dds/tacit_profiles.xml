<?xml version="1.0" encoding="UTF-8"?>
<!--
  Tacit's DDS profiles: participants (transports, discovery) and the QoS of every topic.
  The topic table in idl/contract/tacit/contract/topics.hpp names, for each topic, the
  data_writer / data_reader profiles below; no QoS is set in code.

  tacit_localhost (the default): built-in transports off, shared memory plus UDPv4 bound
  to 127.0.0.1 only, metatraffic and initial peers on 127.0.0.1 (like ROS 2's
  localhost-only mode). Nothing is sent on any other interface.

  Several hosts (one machine per robot, deploy/MULTIHOST.md): UDPv4 only, no shared memory,
  on every interface the host has.
    tacit_multihost:           clients of a Fast DDS Discovery Server (`fastdds discovery`);
                               its address comes from TACIT_DISCOVERY_SERVER ("ip:port", or
                               "ip1:port1;ip2:port2" for several servers, server id = position,
                               as ROS_DISCOVERY_SERVER), never from this file.
    tacit_multihost_multicast: simple discovery over multicast, no server (one LAN segment).

  Data sharing is off in every writer and reader profile: with Fast DDS 2.9 a process could
  hang at exit, a data-sharing listener thread spinning while its participant was torn down
  (seen in about 1 eval in 8 under load); samples go through the shared-memory transport
  instead, at no measurable cost (test2_detections, 20 episodes: 84-105x either way).
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>tacit_shm</transport_id>
        <type>SHM</type>
        <!-- One camera image (208 x 160 BGR, 100 KB) in one message, not two fragments (the
             default is UDP's 65500 bytes); the 512 KB segment still holds five. The localhost
             profile's UDP transport carries only discovery, so it does not cap this (dds.cpp,
             DiscoveryOnlyUdpDescriptor). -->
        <maxMessageSize>131072</maxMessageSize>
        <maxInitialPeersRange>32</maxInitialPeersRange>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>tacit_udp_loopback</transport_id>
        <type>UDPv4</type>
        <maxInitialPeersRange>32</maxInitialPeersRange>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>tacit_udp_any</transport_id>
        <type>UDPv4</type>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="tacit_localhost" is_default_profile="true">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>tacit_shm</transport_id>
          <transport_id>tacit_udp_loopback</transport_id>
        </userTransports>
        <builtin>
          <discovery_config>
            <leaseDuration><sec>3</sec></leaseDuration>
            <leaseAnnouncement><sec>1</sec></leaseAnnouncement>
          </discovery_config>
          <metatrafficUnicastLocatorList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </metatrafficUnicastLocatorList>
          <initialPeersList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </initialPeersList>
        </builtin>
        <participantID>-1</participantID>
        <!-- User data (every topic's samples) over shared memory only, read by
             idl/contract/tacit/contract/dds.cpp: Fast DDS 2.9 otherwise sends each sample on
             every transport, so each camera image also crossed the loopback stack as UDP
             fragments. Discovery stays on UDP 127.0.0.1. -->
        <propertiesPolicy>
          <properties>
            <property><name>tacit.user_data_transport</name><value>shm</value></property>
          </properties>
        </propertiesPolicy>
      </rtps>
    </participant>

    <participant profile_name="tacit_multihost">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>tacit_udp_any</transport_id>
        </userTransports>
        <builtin>
          <discovery_config>
            <discoveryProtocol>CLIENT</discoveryProtocol>
            <leaseDuration><sec>3</sec></leaseDuration>
            <leaseAnnouncement><sec>1</sec></leaseAnnouncement>
            <clientAnnouncementPeriod><sec>0</sec><nanosec>250000000</nanosec></clientAnnouncementPeriod>
          </discovery_config>
        </builtin>
        <participantID>-1</participantID>
      </rtps>
    </participant>

    <participant profile_name="tacit_multihost_multicast">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>tacit_udp_any</transport_id>
        </userTransports>
        <builtin>
          <discovery_config>
            <discoveryProtocol>SIMPLE</discoveryProtocol>
            <leaseDuration><sec>3</sec></leaseDuration>
            <leaseAnnouncement><sec>1</sec></leaseAnnouncement>
          </discovery_config>
        </builtin>
        <participantID>-1</participantID>
      </rtps>
    </participant>

    <!-- Sensing: best-effort, newest only. The sim bridge re-sends an unanswered tick in
         lockstep, so a lost sample costs time, never correctness.
         Liveliness: writers offer a lease (sensing 1 s, poses 250 ms); readers request none
         (infinite, compatible with any offer). A reader with a lease makes Fast DDS 2.9
         re-arm its liveliness timer on every sample, a wake-up of the participant's event
         thread each time (about 30 context switches a tick per agent in lockstep), and 2.9
         does not report lapsed writers to best-effort readers anyway: the agent keeps the
         teammates' lease itself, from the lease its own pose writer offers (agents/main.cpp). -->
    <data_writer profile_name="sensing_writer">
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <liveliness><kind>AUTOMATIC</kind><lease_duration><sec>1</sec></lease_duration><announcement_period><sec>0</sec><nanosec>300000000</nanosec></announcement_period></liveliness>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
    </data_writer>
    <data_reader profile_name="sensing_reader">
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>2</depth></historyQos></topic>
      <!-- Writers then send each sample's key hash: without it Fast DDS 2.9 deserialised
           every sample, image and all, in the listener thread just to find its key. -->
      <expectsInlineQos>true</expectsInlineQos>
    </data_reader>

    <!-- Team poses: best-effort keep-last per robot (keyed); liveliness so a silent
         teammate is noticed. Readers keep a few per robot: in lockstep an agent must use
         its teammates' previous-tick poses even when the next one has already arrived. -->
    <data_writer profile_name="pose_writer">
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <liveliness><kind>AUTOMATIC</kind><lease_duration><sec>0</sec><nanosec>250000000</nanosec></lease_duration><announcement_period><sec>0</sec><nanosec>80000000</nanosec></announcement_period></liveliness>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
    </data_writer>
    <data_reader profile_name="pose_reader">
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>4</depth></historyQos></topic>
    </data_reader>

    <!-- Motion commands: best-effort newest; the robot stops on its own when they go
         stale (command_timeout_s in the scenario). -->
    <data_writer profile_name="command_writer">
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
    </data_writer>
    <data_reader profile_name="command_reader">
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>2</depth></historyQos></topic>
    </data_reader>

    <!-- Status, truth: best-effort newest, for viewers and evaluation. -->
    <data_writer profile_name="telemetry_writer">
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
    </data_writer>
    <data_reader profile_name="telemetry_reader">
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>4</depth></historyQos></topic>
    </data_reader>

    <!-- Teleop commands: reliable, a short history; the agent uses the newest. A heartbeat
         every 100 ms (default 3 s): readers acknowledge on heartbeats, and a trainer flushes
         its last command (stop) before it exits. -->
    <data_writer profile_name="teleop_writer">
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <publishMode><kind>SYNCHRONOUS</kind></publishMode>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>8</depth></historyQos></topic>
      <times><heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod></times>
    </data_writer>
    <data_reader profile_name="teleop_reader">
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>8</depth></historyQos></topic>
    </data_reader>

    <!-- Game state: reliable and transient-local, so a late joiner gets the recent states;
         a history of 16 so no transition (goal, then waiting) is overwritten unseen. A
         heartbeat every 100 ms repairs a sample lost on a lossy link within a tick or two
         (the default, 3 s, would leave a robot that missed 'kick-off' standing). -->
    <data_writer profile_name="state_writer">
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>16</depth></historyQos></topic>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod>
      </times>
    </data_writer>
    <data_reader profile_name="state_reader">
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>16</depth></historyQos></topic>
    </data_reader>

    <!-- Control requests and training samples: reliable, nothing lost. A keep-all writer
         rarely piggybacks a heartbeat on its data, so readers acknowledge on the periodic
         one: every 100 ms rather than Fast DDS's 3 s, or a trainer waiting for the sim to
         acknowledge a reset waited 2 s on each (a training ran at a fifth of its speed). -->
    <data_writer profile_name="reliable_writer">
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <topic><historyQos><kind>KEEP_ALL</kind></historyQos></topic>
      <times><heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod></times>
    </data_writer>
    <data_reader profile_name="reliable_reader">
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <topic><historyQos><kind>KEEP_ALL</kind></historyQos></topic>
    </data_reader>
  </profiles>
</dds>
