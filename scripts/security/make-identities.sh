#!/usr/bin/env bash
# Makes everything DDS-Security (Fast DDS builtin.PKI-DH + builtin.Access-Permissions +
# builtin.AES-GCM-GMAC) needs to run Cipher with `--security DIR`, using openssl only:
#
#   OUT_DIR/ca/ca.pem, ca.key        certificate authority (ECDSA P-256; the key stays here)
#   OUT_DIR/governance.xml|.p7s      domain rules, signed by the CA (S/MIME)
#   OUT_DIR/permissions.xml|.p7s     one grant per identity, signed by the CA
#   OUT_DIR/server/                  the server identity
#   OUT_DIR/NAME/                    one identity per NAME
#
# Each identity folder holds cert.pem, key.pem, ca.pem, governance.p7s and permissions.p7s:
# pass the folder to `cipher-server --security DIR` or `cipher ... --security DIR`.
# A NAME `server-*` (e.g. server-2) is an extra server identity with the server's permissions
# (to run a second server); every other NAME is a client identity.
#
# Usage: scripts/security/make-identities.sh OUT_DIR NAME...
# Refuses (exit 2) when OUT_DIR exists and is not empty, so existing keys are never overwritten.
# Environment: CIPHER_SECURITY_DAYS (validity, default 3650), CIPHER_SECURITY_ORG (O= of every
# subject, default Cipher), CIPHER_SECURITY_PROTECTION: `full` (default: discovery, liveliness,
# whole RTPS messages, submessages and payloads encrypted) or `payload` (discovery, liveliness and
# payloads encrypted, RTPS messages and submessages not protected: cheaper for large results, but
# heartbeats and acknowledgements travel unauthenticated; docs/SECURITY.md).
set -euo pipefail

usage() {
  echo "usage: $0 OUT_DIR NAME..." >&2
  echo "  NAME: [A-Za-z0-9_.-]+; server-* names are extra servers, the rest clients" >&2
  exit 2
}

[[ $# -ge 1 ]] || usage
out="$1"
shift
names=("$@")
days="${CIPHER_SECURITY_DAYS:-3650}"
org="${CIPHER_SECURITY_ORG:-Cipher}"
protection="${CIPHER_SECURITY_PROTECTION:-full}"
case "$protection" in
  full) rtps_kind=ENCRYPT; metadata_kind=ENCRYPT ;;
  payload) rtps_kind=NONE; metadata_kind=NONE ;;
  *) echo "$0: CIPHER_SECURITY_PROTECTION must be full or payload, not '$protection'" >&2; exit 2 ;;
esac

command -v openssl >/dev/null || { echo "$0: openssl not found (apt-get install openssl)" >&2; exit 2; }
if [[ -e "$out" && ! -d "$out" ]]; then
  echo "$0: $out exists and is not a folder" >&2
  exit 2
fi
if [[ -d "$out" && -n "$(ls -A "$out")" ]]; then
  echo "$0: $out is not empty; refusing to overwrite identities (remove it or pick another folder)" >&2
  exit 2
fi
declare -A seen=([server]=1 [ca]=1)
for name in "${names[@]}"; do
  if [[ ! "$name" =~ ^[A-Za-z0-9_.-]+$ ]]; then
    echo "$0: bad NAME '$name' (letters, digits, '_', '.', '-' only)" >&2
    exit 2
  fi
  if [[ -n "${seen[$name]:-}" ]]; then
    echo "$0: NAME '$name' given twice or reserved (server and ca are made anyway)" >&2
    exit 2
  fi
  seen[$name]=1
done

mkdir -p "$out/ca"
chmod 700 "$out/ca"
ca="$out/ca"

# --- certificate authority ---------------------------------------------------------------------
openssl genpkey -algorithm EC -pkeyopt ec_paramgen_curve:P-256 -out "$ca/ca.key" 2>/dev/null
openssl req -x509 -new -key "$ca/ca.key" -sha256 -days "$days" -subj "/O=$org/CN=$org CA" \
  -addext "basicConstraints=critical,CA:TRUE" -addext "keyUsage=critical,keyCertSign,cRLSign,digitalSignature" \
  -out "$ca/ca.pem"

# --- identities --------------------------------------------------------------------------------
ext="$ca/identity.ext"
cat >"$ext" <<'EOF'
basicConstraints=critical,CA:FALSE
keyUsage=critical,digitalSignature,keyAgreement
EOF

make_identity() {
  local name="$1" dir="$out/$1"
  mkdir -p "$dir"
  chmod 700 "$dir"
  openssl genpkey -algorithm EC -pkeyopt ec_paramgen_curve:P-256 -out "$dir/key.pem" 2>/dev/null
  chmod 600 "$dir/key.pem"
  openssl req -new -key "$dir/key.pem" -subj "/O=$org/CN=$name" -out "$dir/cert.csr"
  openssl x509 -req -in "$dir/cert.csr" -CA "$ca/ca.pem" -CAkey "$ca/ca.key" -CAcreateserial \
    -CAserial "$ca/ca.srl" -days "$days" -sha256 -extfile "$ext" -out "$dir/cert.pem" 2>/dev/null
  rm -f "$dir/cert.csr"
}

# Topics as the project names them (idl/include/cipher/protocol/dds.hpp, topics::).
requests=(cipher/goal cipher/cancel_request cipher/result_request)
replies=(cipher/goal_response cipher/feedback cipher/result cipher/cancel_response cipher/server_status)
# A server also reads the status topic at start: another live server with its id makes it refuse
# to start (server ids are unique in a domain).
server_reads=("${requests[@]}" cipher/server_status)

topic_list() {
  local indent="$1"
  shift
  local t
  for t in "$@"; do printf '%s<topic>%s</topic>\n' "$indent" "$t"; done
}

# grant NAME PUBLISH_TOPICS... -- SUBSCRIBE_TOPICS...
grant() {
  local name="$1"
  shift
  local pub=() sub=() side=pub t
  for t in "$@"; do
    if [[ "$t" == "--" ]]; then side=sub; continue; fi
    if [[ $side == pub ]]; then pub+=("$t"); else sub+=("$t"); fi
  done
  cat <<EOF
    <grant name="$name">
      <subject_name>CN=$name,O=$org</subject_name>
      <validity>
        <not_before>$not_before</not_before>
        <not_after>$not_after</not_after>
      </validity>
      <allow_rule>
        <domains>
          <id_range><min>0</min><max>232</max></id_range>
        </domains>
        <publish>
          <topics>
$(topic_list '            ' "${pub[@]}")
          </topics>
        </publish>
        <subscribe>
          <topics>
$(topic_list '            ' "${sub[@]}")
          </topics>
        </subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
EOF
}

not_before="$(date -u -d '-1 day' +%Y-%m-%dT%H:%M:%S)"
not_after="$(date -u -d "+$days days" +%Y-%m-%dT%H:%M:%S)"

make_identity server
for name in "${names[@]}"; do make_identity "$name"; done

# --- governance: every cipher/* topic encrypted, nobody joins without a valid identity --------
cat >"$out/governance.xml" <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-Security/20170801/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains>
        <id_range><min>0</min><max>232</max></id_range>
      </domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>$rtps_kind</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>cipher/*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>$metadata_kind</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
EOF

# --- permissions: servers answer, clients ask, nobody else anything ----------------------------
{
  cat <<'EOF'
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-Security/20170801/omg_shared_ca_permissions.xsd">
  <permissions>
EOF
  grant server "${replies[@]}" -- "${server_reads[@]}"
  for name in "${names[@]}"; do
    if [[ "$name" == server-* ]]; then
      grant "$name" "${replies[@]}" -- "${server_reads[@]}"
    else
      grant "$name" "${requests[@]}" -- "${replies[@]}"
    fi
  done
  cat <<'EOF'
  </permissions>
</dds>
EOF
} >"$out/permissions.xml"

for doc in governance permissions; do
  openssl smime -sign -in "$out/$doc.xml" -text -out "$out/$doc.p7s" -signer "$ca/ca.pem" -inkey "$ca/ca.key"
done

for name in server "${names[@]}"; do
  cp "$ca/ca.pem" "$out/governance.p7s" "$out/permissions.p7s" "$out/$name/"
done

echo "identities in $out: server ${names[*]} (CA key: $ca/ca.key, keep it private)"
