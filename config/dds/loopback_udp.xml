<?xml version="1.0" encoding="UTF-8" ?>
<!--
  rotorwashd loopback DDS profile without shared memory (Fast DDS 2.9 XML
  profiles), for the systemd service (config/systemd/rotorwashd.service).

  Same as loopback.xml (UDPv4 bound to 127.0.0.1, unicast-only discovery
  through initialPeersList, no multicast) but with no SHM transport. The
  service runs as its own user (DynamicUser); Fast DDS 2.9 sends to a peer of
  the same host through shared memory whenever both have SHM, and the
  segments of one user cannot be opened by another: the endpoints match but
  no sample is delivered. Without SHM here, every peer of the service talks
  to it over UDP, whatever its own profile says.

  The participant profile keeps the name "rotorwash_loopback" and is the
  default profile, so code that asks for the loopback profile by name, or for
  none, gets this one when the daemon is given this file.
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
             0..maxInitialPeersRange-1; the default of 4 stops unicast
             discovery beyond 4 participants on the host. -->
        <maxInitialPeersRange>32</maxInitialPeersRange>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="rotorwash_loopback" is_default_profile="true">
      <rtps>
        <name>rotorwashd</name>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>rw_udpv4_loopback</transport_id>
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
