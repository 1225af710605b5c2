<?xml version="1.0" encoding="UTF-8" ?>
<!-- QoS of the LOST topics (docs/architecture.md, "Topics and QoS"). Code
     chooses these by name and holds no QoS of its own. Fast DDS 2.x reads this
     file from FASTRTPS_DEFAULT_PROFILES_FILE, or from the path an agent's
     config gives under dds.profiles. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <!-- UDP only by default, and data-sharing OFF in every endpoint profile
         below. Fast DDS 2.9 keeps shared-memory transport ports and
         data-sharing pools in /dev/shm; a killed process (kill -9, the OOM
         killer, a watchdog) leaves them behind, and peers can stop hearing
         the restarted process (upstream issues; once in our CI, lost-ctl did
         not see an agent restarted after kill -9 for 70 s). A team sends a
         few small samples per robot per second, so loopback UDP costs
         nothing that matters, and UDP is what separate hosts need anyway. -->
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>lost_udp</transport_id>
        <type>UDPv4</type>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>lost_shm</transport_id>
        <type>SHM</type>
      </transport_descriptor>
      <!-- UDPv4 bound to the loopback interface only: unicast and discovery
           multicast (239.255.0.1, sent through 127.0.0.1) never leave the
           host. For local teams, tests, benches and CI. -->
      <transport_descriptor>
        <transport_id>lost_udp_local</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
      </transport_descriptor>
    </transport_descriptors>

    <!-- Every team profile turns the Writer Liveliness Protocol off. No LOST
         topic asks for liveliness (each keeps the default: automatic, with
         an infinite lease), so its reliable builtin endpoints carried
         nothing but their own heartbeats and acknacks: a tenth of the
         datagrams while 100 agents discovered each other by multicast, a
         third through a discovery server (docs/experiments.md, "Bring-up
         of 100 agents"). -->
    <participant profile_name="lost_participant" is_default_profile="true">
      <rtps>
        <name>lost</name>
        <builtin>
          <use_WriterLivelinessProtocol>false</use_WriterLivelinessProtocol>
        </builtin>
        <userTransports>
          <transport_id>lost_udp</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>

    <!-- Local runs (deploy/lost-team, every test and bench script): the
         same as lost_participant, on loopback only, so that nothing a local
         team sends leaves the machine. -->
    <participant profile_name="lost_participant_local">
      <rtps>
        <name>lost</name>
        <builtin>
          <use_WriterLivelinessProtocol>false</use_WriterLivelinessProtocol>
        </builtin>
        <userTransports>
          <transport_id>lost_udp_local</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>

    <!-- lost_participant_local with builtin traffic to the multicast group
         after discovery, too (avoid_builtin_multicast false), for a crowd of
         agents on one host. Fast DDS 2.9 sends a participant's announcement
         again to every participant it knows each time it discovers one, so
         N agents starting together send N^3 unicast datagrams (a million
         at 100, most of them dropped by full socket buffers); to the group
         it is one send whoever listens. Not the default: Fast DDS 2.9 (its
         statistics module) aborts on an assertion when a process that holds
         several participants on this profile deletes them (as the
         integration tests do); one participant per process (lost-agent on a
         sim body, lost-monitor, lost-ctl) ran clean. On a real network
         (Wi-Fi above all) multicast is slow and lossy: keep lost_participant. -->
    <participant profile_name="lost_participant_local_multicast">
      <rtps>
        <name>lost</name>
        <builtin>
          <avoid_builtin_multicast>false</avoid_builtin_multicast>
          <use_WriterLivelinessProtocol>false</use_WriterLivelinessProtocol>
        </builtin>
        <userTransports>
          <transport_id>lost_udp_local</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>

    <!-- lost_participant_local_multicast with static endpoint discovery
         (<EDP>STATIC</EDP>), for the largest teams on one host. Every member
         has the same few endpoints, so TeamParticipant describes them once
         (dds/static_discovery.hpp) and a trail writer and reader match as
         soon as participant discovery has found the other: no reliable
         endpoint exchange per pair, whose heartbeats and acknacks kept 100
         agents from hearing each other for half a minute. Every participant
         of the team's domain must use it (lost-monitor and lost-ctl too),
         one team per domain, and neither DDS Security nor a discovery
         server goes with it. Loopback only: across network namespaces Fast
         DDS 2.9 crashed with it (a data race in EDPStatic when a
         participant's announcements came on two receive threads; with them
         all by multicast, its statistics module's assertion at exit). -->
    <participant profile_name="lost_participant_local_static">
      <rtps>
        <name>lost</name>
        <builtin>
          <discovery_config>
            <EDP>STATIC</EDP>
          </discovery_config>
          <avoid_builtin_multicast>false</avoid_builtin_multicast>
          <use_WriterLivelinessProtocol>false</use_WriterLivelinessProtocol>
        </builtin>
        <userTransports>
          <transport_id>lost_udp_local</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>

    <!-- Shared memory and loopback UDP, for processes on one host that want
         shared memory; see above for what a killed process leaves behind.
         Never across network namespaces: shared memory crosses them on one
         machine. -->
    <participant profile_name="lost_participant_shm">
      <rtps>
        <name>lost</name>
        <builtin>
          <use_WriterLivelinessProtocol>false</use_WriterLivelinessProtocol>
        </builtin>
        <userTransports>
          <transport_id>lost_shm</transport_id>
          <transport_id>lost_udp_local</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>

    <!-- Discovery through a Fast DDS discovery server (`fastdds discovery -i 0
         -l 127.0.0.1 -p 11811`), for networks without multicast and for large
         fleets: each participant is a client of server 0. An agent's
         dds.discovery_server (or the discovery-server option of lost-monitor and lost-ctl)
         puts any profile on a server at another address. -->
    <participant profile_name="lost_participant_client">
      <rtps>
        <name>lost</name>
        <builtin>
          <use_WriterLivelinessProtocol>false</use_WriterLivelinessProtocol>
          <discovery_config>
            <discoveryProtocol>CLIENT</discoveryProtocol>
            <discoveryServersList>
              <RemoteServer prefix="44.53.00.5f.45.50.52.4f.53.49.4d.41">
                <metatrafficUnicastLocatorList>
                  <locator>
                    <udpv4>
                      <address>127.0.0.1</address>
                      <port>11811</port>
                    </udpv4>
                  </locator>
                </metatrafficUnicastLocatorList>
              </RemoteServer>
            </discoveryServersList>
          </discovery_config>
        </builtin>
        <userTransports>
          <transport_id>lost_udp</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>

    <!-- lost_participant_client on loopback only, for local runs with a
         discovery server on 127.0.0.1. -->
    <participant profile_name="lost_participant_local_client">
      <rtps>
        <name>lost</name>
        <builtin>
          <use_WriterLivelinessProtocol>false</use_WriterLivelinessProtocol>
          <discovery_config>
            <discoveryProtocol>CLIENT</discoveryProtocol>
            <discoveryServersList>
              <RemoteServer prefix="44.53.00.5f.45.50.52.4f.53.49.4d.41">
                <metatrafficUnicastLocatorList>
                  <locator>
                    <udpv4>
                      <address>127.0.0.1</address>
                      <port>11811</port>
                    </udpv4>
                  </locator>
                </metatrafficUnicastLocatorList>
              </RemoteServer>
            </discoveryServersList>
          </discovery_config>
        </builtin>
        <userTransports>
          <transport_id>lost_udp_local</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>

    <!-- lost/trail: best-effort, volatile, keep-last 1 (per robot: the topic is keyed). -->
    <data_writer profile_name="lost_trail_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_writer>
    <data_reader profile_name="lost_trail_reader">
      <topic>
        <!-- One instance per robot: Fast DDS's default of 10 would drop the
             eleventh team-mate's trails. 0 is unlimited. An instance is the
             robot's name, whoever writes it: a writer forging that name
             shares the robot's instance, and at depth 1 each forged sample
             replaced the robot's own before the reader took it (a flood
             lost three of four robots every trail of the fourth). At depth
             32 a real trail survives 31 forgeries of its name between two
             takes; the reader drops the forged ones (forged_sender). Fast
             DDS takes no bound on all samples with unlimited instances: the
             reader's loop, which takes everything, keeps the history short. -->
        <historyQos><kind>KEEP_LAST</kind><depth>32</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>0</max_samples>
          <max_instances>0</max_instances>
          <max_samples_per_instance>32</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_reader>

    <!-- lost/trip: reliable, transient-local, deep history, so a monitor that
         restarts gets every trip back. -->
    <data_writer profile_name="lost_trip_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>5000</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>5000</max_samples>
          <max_instances>1</max_instances>
          <max_samples_per_instance>5000</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_writer>
    <data_reader profile_name="lost_trip_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>5000</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>0</max_samples>
          <max_instances>0</max_instances>
          <max_samples_per_instance>5000</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_reader>

    <!-- lost/status: reliable, transient-local, keep-last 1. -->
    <data_writer profile_name="lost_status_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_writer>
    <data_reader profile_name="lost_status_reader">
      <topic>
        <!-- Depth 8, not 1: as for trails, so that forged statuses in a
             robot's name do not replace its own before they are taken. -->
        <historyQos><kind>KEEP_LAST</kind><depth>8</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>0</max_samples>
          <max_instances>0</max_instances>
          <max_samples_per_instance>8</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_reader>

    <!-- lost/event: reliable, volatile. -->
    <data_writer profile_name="lost_event_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>16</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_writer>
    <data_reader profile_name="lost_event_reader">
      <topic>
        <!-- One instance for every robot's Events: an operator's Event must
             outlast a flood of others' until the agent takes it. -->
        <historyQos><kind>KEEP_LAST</kind><depth>256</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_reader>

    <!-- The robot's ROS 2 graph (drivers/ros2 and lost-rosbot), on its own
         participant in ROS_DOMAIN_ID. No partitions: ROS 2 uses none. UDP
         only, as for the team: shared memory does not work across Fast DDS
         versions, and a ROS 2 robot's Fast DDS is not ours. ROS messages hold
         unbounded sequences (a scan's ranges, a path's poses), so every
         ROS 2 endpoint lets its payloads grow (PREALLOCATED_WITH_REALLOC). -->
    <participant profile_name="ros2_participant">
      <rtps>
        <name>lost_ros2</name>
        <userTransports>
          <transport_id>lost_udp</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>
    <!-- ros2_participant on loopback only: lost-rosbot beside its agent, tests. -->
    <participant profile_name="ros2_participant_local">
      <rtps>
        <name>lost_ros2</name>
        <userTransports>
          <transport_id>lost_udp_local</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>
    <!-- odom, scan and clock: best-effort, so that it matches any writer (a base's reliable odometry, a laser's best-effort sensor QoS). -->
    <data_reader profile_name="ros2_sensor_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>20</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_reader>
    <!-- lost-rosbot's odom, scan, clock: reliable, so that any reader matches (RViz subscribes reliable). -->
    <data_writer profile_name="ros2_sensor_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>5</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_writer>
    <!-- cmd_vel: reliable and volatile; only the latest command matters. -->
    <data_writer profile_name="ros2_command_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_writer>
    <!-- lost-rosbot's cmd_vel: best-effort, so that any teleop or agent matches. -->
    <data_reader profile_name="ros2_command_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_reader>
    <!-- <ns>/lost/event (std_msgs/String): reliable, so that no Event is lost. -->
    <data_reader profile_name="ros2_event_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>10</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_reader>
    <!-- lost-rosbot's Events at Places. -->
    <data_writer profile_name="ros2_event_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>10</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_writer>
    <!-- <ns>/lost/trail and <ns>/lost/hint for RViz and Foxglove. -->
    <data_writer profile_name="ros2_view_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_writer>
  </profiles>
</dds>
