#!/usr/bin/env bash
# Makes a development PKI for graspd's DDS Security (docs/dds.md, "Security"): an identity CA
# and a permissions CA, a certificate and key for each of graspd, an operator, an observer and a
# perception node, and the governance and permissions documents (config/dds_security/) signed by
# the permissions CA. Each role gets a folder that is everything one participant needs:
#
#   OUT/graspd/   OUT/operator/   OUT/observer/   OUT/perception/
#     identity_ca.pem     the identity CA's certificate (whom to trust)
#     permissions_ca.pem  the permissions CA's certificate (who signs the rules)
#     cert.pem, key.pem   this participant's identity (key mode 0600)
#     governance.p7s      the domain's rules, signed
#     permissions.p7s     every role's grants, signed
#
# graspctl takes a role's folder as `--security OUT/operator`; graspd's configuration names the
# files of OUT/graspd one by one (dds.security). The CA keys stay in OUT/ca (mode 0700): with
# them anyone may mint an operator. For a lab, keep them off the control PC, or use the lab's
# own CA and only sign the documents here.
#
# Usage: scripts/make_dds_pki.sh OUT_DIR [--days N] [--organisation NAME]
#   --days N            validity of the certificates and grants (default 365)
#   --organisation NAME the O= of every subject (default "graspd development PKI")
# Needs openssl (scripts/setup.sh installs it). Refuses to write into a folder that already
# holds a PKI, so that a key in use is never overwritten.
set -euo pipefail

usage() { sed -n 's/^# \{0,1\}//;/^Usage:/,/^Needs/p' "$0" | sed '$d' >&2; exit 2; }
[ $# -ge 1 ] || usage
out=$1; shift
days=365
organisation="graspd development PKI"
while [ $# -gt 0 ]; do
  case $1 in
    --days) days=${2:?--days needs a number}; shift 2 ;;
    --organisation) organisation=${2:?--organisation needs a name}; shift 2 ;;
    *) echo "make_dds_pki: unknown option $1" >&2; usage ;;
  esac
done
[[ $days =~ ^[0-9]+$ ]] && [ "$days" -ge 1 ] && [ "$days" -le 3650 ] || { echo "make_dds_pki: --days: expected 1 … 3650, got $days" >&2; exit 2; }
[[ $organisation =~ ^[A-Za-z0-9\ ._-]{1,64}$ ]] || { echo "make_dds_pki: --organisation: letters, digits, space, . _ - only (1 … 64)" >&2; exit 2; }
[ -e "$out/ca" ] && { echo "make_dds_pki: $out/ca exists: not overwriting a PKI" >&2; exit 1; }

here=$(cd "$(dirname "$0")/.." && pwd)
templates=$here/config/dds_security
roles=(graspd operator observer perception)
mkdir -p "$out"
umask 077
mkdir -p "$out/ca"
cd "$out"

# P-256 ECDSA keys: what the builtin PKI-DH plugin signs with (besides RSA-2048), and small.
key() { openssl genpkey -algorithm EC -pkeyopt ec_paramgen_curve:prime256v1 -out "$1" 2>/dev/null; }

ca() {  # ca NAME: a self-signed CA certificate ca/NAME.pem and its key ca/NAME.key
  key "ca/$1.key"
  # digitalSignature: the permissions CA signs the documents itself (S/MIME checks the purpose).
  openssl req -x509 -new -key "ca/$1.key" -sha256 -days "$days" -subj "/O=$organisation/CN=graspd $1" \
    -addext "basicConstraints=critical,CA:TRUE" -addext "keyUsage=critical,keyCertSign,cRLSign,digitalSignature" -out "ca/$1.pem"
}
ca identity_ca
ca permissions_ca

# The grant's subject as Fast DDS reads it from a certificate (RFC 2253: CN first).
subject() { openssl x509 -in "$1" -noout -subject -nameopt RFC2253 | sed 's/^subject=//'; }

for role in "${roles[@]}"; do
  mkdir -p "$role"
  key "$role/key.pem"
  openssl req -new -key "$role/key.pem" -subj "/O=$organisation/CN=$role" -out "ca/$role.csr"
  printf 'basicConstraints=CA:FALSE\nkeyUsage=critical,digitalSignature,keyAgreement\n' > "ca/$role.ext"
  openssl x509 -req -in "ca/$role.csr" -CA ca/identity_ca.pem -CAkey ca/identity_ca.key -CAcreateserial \
    -sha256 -days "$days" -extfile "ca/$role.ext" -out "$role/cert.pem" 2>/dev/null
done

# The grants: each role's subject and the validity of its certificate.
not_before=$(date -u +%Y-%m-%dT%H:%M:%S)
not_after=$(date -u -d "+$days days" +%Y-%m-%dT%H:%M:%S)
sed -e "s|@GRASPD_SUBJECT@|$(subject graspd/cert.pem)|" -e "s|@OPERATOR_SUBJECT@|$(subject operator/cert.pem)|" \
    -e "s|@OBSERVER_SUBJECT@|$(subject observer/cert.pem)|" -e "s|@PERCEPTION_SUBJECT@|$(subject perception/cert.pem)|" -e "s|@NOT_BEFORE@|$not_before|g" \
    -e "s|@NOT_AFTER@|$not_after|g" "$templates/permissions.xml.in" > ca/permissions.xml
cp "$templates/governance.xml" ca/governance.xml
for doc in governance permissions; do
  openssl smime -sign -in "ca/$doc.xml" -text -signer ca/permissions_ca.pem -inkey ca/permissions_ca.key -out "ca/$doc.p7s"
done

umask 022
for role in "${roles[@]}"; do
  cp ca/identity_ca.pem "$role/identity_ca.pem"
  cp ca/permissions_ca.pem "$role/permissions_ca.pem"
  cp ca/governance.p7s ca/permissions.p7s "$role/"
  chmod 0644 "$role"/*.pem "$role"/*.p7s
  chmod 0600 "$role/key.pem"
  chmod 0755 "$role"
done
echo "make_dds_pki: $out/{graspd,operator,observer,perception} valid until $not_after UTC (CA keys in $out/ca)"
