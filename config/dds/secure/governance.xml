<?xml version="1.0" encoding="UTF-8"?>
<!--
  rotorwashd DDS Security governance (OMG DDS Security 1.1, Fast DDS 2.9
  builtin.Access-Permissions). Sign it with the permissions CA before use
  (make_pki.sh does: openssl smime -sign -text); Fast DDS reads only the
  signed .p7s.

  Every participant on the domains 0..232 must authenticate (PKI-DH) and be
  granted the domain by its permissions; unauthenticated participants are
  ignored. The rotorwash/* topics: only the identities the permissions name
  may create readers and writers; discovery (SEDP: topic names, types, QoS),
  liveliness and the whole RTPS message are encrypted with AES-GCM, and so is
  every sample. Topics outside rotorwash/* match no rule and cannot be
  created. Participant announcements (SPDP) stay in clear, as DDS Security
  requires: they carry the participant's GUID, locators, its name from the
  XML profile and its identity certificate's subject, never a topic name.
-->
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains>
        <id_range>
          <min>0</min>
          <max>232</max>
        </id_range>
      </domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>ENCRYPT</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>rotorwash/*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
