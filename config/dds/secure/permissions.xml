<?xml version="1.0" encoding="UTF-8"?>
<!--
  rotorwashd DDS Security permissions template (OMG DDS Security 1.1, Fast DDS
  2.9 builtin.Access-Permissions): one grant per role. make_pki.sh replaces
  @DAEMON_SUBJECT@, @STATION_SUBJECT@, @OBSERVER_SUBJECT@ (the certificates'
  subjects in RFC 2253 form, `openssl x509 -noout -subject -nameopt RFC2253`),
  @NOT_BEFORE@ and @NOT_AFTER@, and signs the result with the permissions CA.
  A deployment adds one grant per identity (e.g. a grant per station seat,
  copying the station grant) or one certificate per role shared by its seats.

  Roles (topic names are the ICD's, ../shared/ICD.md):
  - daemon: publishes the outputs, subscribes to the inputs;
  - station: publishes the inputs aircraft_state, object_spec, environment,
    personnel_state, flow_query and subscribes to the outputs;
  - observer: subscribes to the outputs only.
  Anything not allowed is denied (<default>DENY</default>).
-->
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-Security/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="rotorwashd">
      <subject_name>@DAEMON_SUBJECT@</subject_name>
      <validity>
        <not_before>@NOT_BEFORE@</not_before>
        <not_after>@NOT_AFTER@</not_after>
      </validity>
      <allow_rule>
        <domains>
          <id_range>
            <min>0</min>
            <max>232</max>
          </id_range>
        </domains>
        <publish>
          <topics>
            <topic>rotorwash/object_pose</topic>
            <topic>rotorwash/cable_state</topic>
            <topic>rotorwash/hazard_grid</topic>
            <topic>rotorwash/personnel_hazard</topic>
            <topic>rotorwash/wake_geometry</topic>
            <topic>rotorwash/flow_result</topic>
            <topic>rotorwash/server_status</topic>
            <topic>rotorwash/event</topic>
          </topics>
        </publish>
        <subscribe>
          <topics>
            <topic>rotorwash/aircraft_state</topic>
            <topic>rotorwash/object_spec</topic>
            <topic>rotorwash/environment</topic>
            <topic>rotorwash/personnel_state</topic>
            <topic>rotorwash/flow_query</topic>
          </topics>
        </subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
    <grant name="station">
      <subject_name>@STATION_SUBJECT@</subject_name>
      <validity>
        <not_before>@NOT_BEFORE@</not_before>
        <not_after>@NOT_AFTER@</not_after>
      </validity>
      <allow_rule>
        <domains>
          <id_range>
            <min>0</min>
            <max>232</max>
          </id_range>
        </domains>
        <publish>
          <topics>
            <topic>rotorwash/aircraft_state</topic>
            <topic>rotorwash/object_spec</topic>
            <topic>rotorwash/environment</topic>
            <topic>rotorwash/personnel_state</topic>
            <topic>rotorwash/flow_query</topic>
          </topics>
        </publish>
        <subscribe>
          <topics>
            <topic>rotorwash/object_pose</topic>
            <topic>rotorwash/cable_state</topic>
            <topic>rotorwash/hazard_grid</topic>
            <topic>rotorwash/personnel_hazard</topic>
            <topic>rotorwash/wake_geometry</topic>
            <topic>rotorwash/flow_result</topic>
            <topic>rotorwash/server_status</topic>
            <topic>rotorwash/event</topic>
          </topics>
        </subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
    <grant name="observer">
      <subject_name>@OBSERVER_SUBJECT@</subject_name>
      <validity>
        <not_before>@NOT_BEFORE@</not_before>
        <not_after>@NOT_AFTER@</not_after>
      </validity>
      <allow_rule>
        <domains>
          <id_range>
            <min>0</min>
            <max>232</max>
          </id_range>
        </domains>
        <subscribe>
          <topics>
            <topic>rotorwash/object_pose</topic>
            <topic>rotorwash/cable_state</topic>
            <topic>rotorwash/hazard_grid</topic>
            <topic>rotorwash/personnel_hazard</topic>
            <topic>rotorwash/wake_geometry</topic>
            <topic>rotorwash/flow_result</topic>
            <topic>rotorwash/server_status</topic>
            <topic>rotorwash/event</topic>
          </topics>
        </subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
