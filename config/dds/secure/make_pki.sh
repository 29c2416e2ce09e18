#!/bin/sh
# Makes a DDS Security PKI for rotorwashd with openssl: an identity CA, a
# permissions CA, the identities daemon, station and observer (ECDSA P-256
# keys, certificates signed by the identity CA), the governance
# (governance.xml here) and the permissions (permissions.xml here, the three
# subjects filled in) signed with `openssl smime` by the permissions CA, and a
# rogue identity from another CA with its own self-signed documents (what an
# outsider can make: it must never be let in).
#
# Usage: make_pki.sh OUT_DIR [DAYS]
#   OUT_DIR  created if missing; existing files in it are replaced
#   DAYS     validity of the certificates and the grants (default 2)
# Environment: RW_PKI_ORG (default "rotorwash test") is the O= of every
# subject; the subjects are CN=<role>,O=$RW_PKI_ORG.
#
# Writes to OUT_DIR:
#   identity_ca.pem, permissions_ca.pem         the two CA certificates
#   <id>_cert.pem, <id>_key.pem                 for id in daemon station observer rogue
#   governance.p7s, permissions.p7s             signed by the permissions CA
#   rogue_ca.pem, rogue_governance.p7s, rogue_permissions.p7s
#   <id>.security.yaml                          the section `security:` naming
#                                               that identity's six files: the
#                                               daemon's config takes it as is,
#                                               rotorwash-station as --security
# Private keys are mode 0600 and are never to be committed. For a deployment:
# README.md, "DDS Security".
set -eu

if [ $# -lt 1 ] || [ $# -gt 2 ]; then
  echo "usage: make_pki.sh OUT_DIR [DAYS]" >&2
  exit 2
fi
out=$1
days=${2:-2}
org=${RW_PKI_ORG:-rotorwash test}
here=$(cd "$(dirname "$0")" && pwd)
command -v openssl >/dev/null || { echo "make_pki.sh: openssl is not installed" >&2; exit 1; }
mkdir -p "$out"
out=$(cd "$out" && pwd)
umask 077
cd "$out"

# v3 extensions of the CAs and of the identities.
cat > ext.cnf <<EOF
[ca]
# digitalSignature: the CA signs the documents too (S/MIME signer purpose).
basicConstraints = critical, CA:TRUE
keyUsage = critical, digitalSignature, keyCertSign, cRLSign
subjectKeyIdentifier = hash
[identity]
basicConstraints = critical, CA:FALSE
keyUsage = critical, digitalSignature, keyAgreement
subjectKeyIdentifier = hash
authorityKeyIdentifier = keyid
EOF

# new_key NAME: an ECDSA P-256 key NAME_key.pem.
new_key() {
  openssl genpkey -algorithm EC -pkeyopt ec_paramgen_curve:P-256 -out "$1_key.pem" 2>/dev/null
}
# new_ca NAME CN: a self-signed CA NAME.pem with key NAME_key.pem.
new_ca() {
  new_key "$1"
  openssl req -new -x509 -key "$1_key.pem" -out "$1.pem" -days "$days" -sha256 \
    -subj "/O=$org/CN=$2" -extensions ca -config ext.cnf 2>/dev/null
}
# new_identity NAME CA [CN]: NAME_cert.pem (CN=CN, default NAME) signed by CA.pem.
new_identity() {
  new_key "$1"
  openssl req -new -key "$1_key.pem" -out "$1.csr" -subj "/O=$org/CN=${3:-$1}" 2>/dev/null
  openssl x509 -req -in "$1.csr" -CA "$2.pem" -CAkey "$2_key.pem" -CAcreateserial \
    -out "$1_cert.pem" -days "$days" -sha256 -extfile ext.cnf -extensions identity 2>/dev/null
  rm -f "$1.csr"
}
# subject NAME: the RFC 2253 subject of NAME_cert.pem, as Fast DDS compares it.
subject() {
  openssl x509 -in "$1_cert.pem" -noout -subject -nameopt RFC2253 | sed 's/^subject=//'
}
# sign IN OUT CA: OUT = IN signed (S/MIME, text) by CA.pem.
sign() {
  openssl smime -sign -text -in "$1" -out "$2" -signer "$3.pem" -inkey "$3_key.pem"
}
# fill_permissions OUT DAEMON STATION OBSERVER: permissions.xml with the
# three subjects and the validity of the grants.
fill_permissions() {
  sed -e "s|@DAEMON_SUBJECT@|$2|" -e "s|@STATION_SUBJECT@|$3|" -e "s|@OBSERVER_SUBJECT@|$4|" \
      -e "s|@NOT_BEFORE@|$not_before|g" -e "s|@NOT_AFTER@|$not_after|g" \
      "$here/permissions.xml" > "$1"
}
# security_yaml ID CA PERMISSIONS_CA GOVERNANCE PERMISSIONS
security_yaml() {
  cat > "$1.security.yaml" <<EOF
# DDS Security files of the identity $1 (made by make_pki.sh).
security:
  identity_ca: $out/$2.pem
  identity_certificate: $out/$1_cert.pem
  private_key: $out/$1_key.pem
  permissions_ca: $out/$3.pem
  governance: $out/$4
  permissions: $out/$5
EOF
}

not_before=$(date -u -d '-1 hour' +%Y-%m-%dT%H:%M:%S)
not_after=$(date -u -d "+$days days" +%Y-%m-%dT%H:%M:%S)

new_ca identity_ca "rotorwash identity CA"
new_ca permissions_ca "rotorwash permissions CA"
for id in daemon station observer; do new_identity "$id" identity_ca; done
sign "$here/governance.xml" governance.p7s permissions_ca
fill_permissions permissions.xml "$(subject daemon)" "$(subject station)" "$(subject observer)"
sign permissions.xml permissions.p7s permissions_ca
for id in daemon station observer; do
  security_yaml "$id" identity_ca permissions_ca governance.p7s permissions.p7s
done

# The rogue: a station's subject on a certificate of a CA nobody trusts, with
# documents of its own (signed by that CA) that grant it a station's topics.
new_ca rogue_ca "rogue CA"
new_identity rogue rogue_ca station
fill_permissions rogue_permissions.xml "CN=nobody,O=$org" "$(subject rogue)" "CN=nobody,O=$org"
sign "$here/governance.xml" rogue_governance.p7s rogue_ca
sign rogue_permissions.xml rogue_permissions.p7s rogue_ca
security_yaml rogue rogue_ca rogue_ca rogue_governance.p7s rogue_permissions.p7s

rm -f ext.cnf ./*.srl
# Certificates and documents are public; the keys (umask 077) stay 0600.
chmod 644 ./*_ca.pem ./*_cert.pem ./*.p7s ./*.xml ./*.yaml
echo "make_pki.sh: PKI in $out (valid $days days)"
