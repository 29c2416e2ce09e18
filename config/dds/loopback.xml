<?xml version="1.0" encoding="UTF-8" ?>
<!--
  rotorwashd loopback DDS profile (Fast DDS 2.9 XML profiles).

  Keeps every byte on this host: the built-in transports (which use every
  interface and multicast) are disabled and replaced by
    - UDPv4 restricted by interfaceWhiteList to 127.0.0.1 (sockets bind to
      127.0.0.1 only), and
    - shared memory (SHM), used for user data between processes of this host.
  Discovery (SPDP) is unicast only: metatrafficUnicastLocatorList is given
  (127.0.0.1, default well-known port) and metatrafficMulticastLocatorList is
  left empty, which makes Fast DDS 2.9 skip its default multicast locator
  (so multicast is never used); participants find each other through initialPeersList
  (127.0.0.1, the well-known unicast ports of participant ids
  0..maxInitialPeersRange-1 on the domain).

  The participant profile "rotorwash_loopback" is the default profile, so a
  participant created without a profile name uses it too. Every test that
  opens a participant uses this file (rw::server::CreateParticipantFromProfile,
  or RW_DDS_PROFILE / FASTRTPS_DEFAULT_PROFILES_FILE pointing here).
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>rw_udpv4_loopback</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
        <!-- Initial peers are probed on the ports of participant ids
             0..maxInitialPeersRange-1; several test processes on one domain
             need more than the default 4 (a daemon, several stations
             and test tools: 32). -->
        <maxInitialPeersRange>32</maxInitialPeersRange>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>rw_shm</transport_id>
        <type>SHM</type>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="rotorwash_loopback" is_default_profile="true">
      <rtps>
        <name>rotorwash</name>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>rw_udpv4_loopback</transport_id>
          <transport_id>rw_shm</transport_id>
        </userTransports>
        <builtin>
          <metatrafficUnicastLocatorList>
            <locator>
              <udpv4>
                <address>127.0.0.1</address>
              </udpv4>
            </locator>
          </metatrafficUnicastLocatorList>
          <initialPeersList>
            <locator>
              <udpv4>
                <address>127.0.0.1</address>
              </udpv4>
            </locator>
          </initialPeersList>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
