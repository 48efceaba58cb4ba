<?xml version="1.0" encoding="UTF-8"?>
<!-- graspd's domain governance (OMG DDS Security 1.1, 9.4.1.2), signed by the permissions CA
     (scripts/make_dds_pki.sh). docs/dds.md, "Security", explains each rule. -->
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-Security/20170801/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains>
        <id_range><min>0</min><max>232</max></id_range>
      </domains>
      <!-- Only participants with a certificate of the identity CA take part. -->
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <!-- And only those with a grant, signed by the permissions CA, for the domain. -->
      <enable_join_access_control>true</enable_join_access_control>
      <!-- Who is there, and who is alive, is told to authenticated participants only. -->
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <!-- Each topic's submessages and data are protected below; no second layer on whole messages. -->
      <rtps_protection_kind>NONE</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>graspd/*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <!-- Reading and writing each topic needs a grant for it (permissions.xml). -->
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <!-- Heartbeats and acknowledgements encrypted and authenticated: no forged resends. -->
          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
          <!-- Goals, commands and what graspd reports: encrypted and authenticated. -->
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
        <topic_rule>
          <!-- Any other topic on the domain: nobody holds a grant for it. -->
          <topic_expression>*</topic_expression>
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
