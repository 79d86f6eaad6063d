#!/usr/bin/env bash
# Creates a throw-away PKI for DDS Security tests and demos (never for a real
# robot): a CA, identities for the hand and the deploy node signed by it, an
# intruder identity signed by a different CA, the governance document (join
# access control, everything encrypted) and per-identity permissions, all
# signed (S/MIME) by the CA, plus a bridge config per identity.
#   scripts/make_test_pki.sh <out-dir> [domain-id]
set -euo pipefail
out=${1:?usage: make_test_pki.sh <out-dir> [domain-id]}
domain=${2:-42}
mkdir -p "$out"
cd "$out"

ca() {  # ca <name>
  openssl ecparam -name prime256v1 -genkey -noout -out "$1_key.pem" 2>/dev/null
  openssl req -x509 -new -key "$1_key.pem" -out "$1.pem" -days 3650 -sha256 \
    -subj "/C=DE/O=tac2motion test/CN=$1" 2>/dev/null
}
identity() {  # identity <name> <ca>
  openssl ecparam -name prime256v1 -genkey -noout -out "$1_key.pem" 2>/dev/null
  openssl req -new -key "$1_key.pem" -out "$1.csr" \
    -subj "/C=DE/O=tac2motion test/CN=$1" 2>/dev/null
  openssl x509 -req -in "$1.csr" -CA "$2.pem" -CAkey "$2_key.pem" \
    -CAcreateserial -out "$1.pem" -days 3650 -sha256 2>/dev/null
  rm -f "$1.csr"
}
sign() {  # sign <xml> <ca>
  openssl smime -sign -in "$1" -text -out "${1%.xml}.p7s" \
    -signer "$2.pem" -inkey "$2_key.pem" 2>/dev/null
}

ca ca
ca rogue_ca
identity t2m_hand ca
identity t2m_deploy ca
identity t2m_intruder rogue_ca

cat > governance.xml <<XML
<?xml version="1.0" encoding="utf-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance">
  <domain_access_rules>
    <domain_rule>
      <domains><id_range><min>0</min><max>232</max></id_range></domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>ENCRYPT</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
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
XML
sign governance.xml ca
# The intruder signs everything with its own CA, as an attacker would: its
# participant starts, but the hand's CA does not authenticate it.
cp governance.xml governance_rogue.xml
sign governance_rogue.xml rogue_ca

for who in t2m_hand t2m_deploy t2m_intruder; do
  cat > "${who}_permissions.xml" <<XML
<?xml version="1.0" encoding="utf-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance">
  <permissions>
    <grant name="${who}">
      <subject_name>CN=${who}, O=tac2motion test, C=DE</subject_name>
      <validity><not_before>2020-01-01T00:00:00</not_before><not_after>2040-01-01T00:00:00</not_after></validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>232</max></id_range></domains>
        <publish><topics><topic>t2m/*</topic></topics></publish>
        <subscribe><topics><topic>t2m/*</topic></topics></subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
XML
  ca_name=ca governance=governance.p7s
  if [ "$who" = t2m_intruder ]; then ca_name=rogue_ca governance=governance_rogue.p7s; fi
  sign "${who}_permissions.xml" "$ca_name"
  cat > "${who}.yaml" <<YAML
dds:
  domain_id: ${domain}
  security:
    enabled: true
    identity_ca: ${ca_name}.pem
    identity_certificate: ${who}.pem
    private_key: ${who}_key.pem
    permissions_ca: ${ca_name}.pem
    governance: ${governance}
    permissions: ${who}_permissions.p7s
YAML
done
echo "make_test_pki: wrote $(pwd) (CA, hand, deploy, intruder; bridge configs *.yaml)"
