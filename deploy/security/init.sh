#!/usr/bin/env bash
# deploy/security/init.sh DIR [--robots r1,r2,...] [--scenario FILE]... [--days N]
#
# Makes (or completes) the DDS Security material of a Tacit team in DIR:
#   DIR/ca.pem, DIR/ca.key                 the CA (ECDSA P-256) of identities and permissions;
#                                          ca.key signs everything below: keep it off the robots
#   DIR/governance.xml, governance.p7s     the governance, S/MIME-signed by the CA
#   DIR/identities/<name>/                 one per participant: cert.pem (signed by the CA),
#                                          key.pem, permissions.xml and permissions.p7s (signed)
# The identities are sim, viewer, eval, and agent_<id> and teleop_<id> for every robot: the
# robots given with --robots, else those of the scenarios given with --scenario, else those
# of every scenario in deploy/scenarios/. What each may write and read comes from the topic
# table through tacit-access (no topic name is written here).
#
# Existing keys and certificates are kept (run it again to add robots); the governance and
# every permissions document are signed afresh each time, valid for N days (default 3650).
# Needs openssl and the built tacit-access (and tacit-sim to read scenarios; TACIT_BUILD_DIR,
# default build/).
set -euo pipefail

ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
BIN="${TACIT_BUILD_DIR:-$ROOT/build}/bin"

die() { printf 'tacit security init: %s\n' "$*" >&2; exit 2; }

[ $# -ge 1 ] || die "usage: deploy/tacit security init DIR [--robots r1,r2] [--scenario FILE]... [--days N]"
DIR=$1
shift
robots="" days=3650 scenarios=()
while [ $# -gt 0 ]; do
  case "$1" in
    --robots) robots=${2:?--robots needs a value}; shift 2 ;;
    --scenario) scenarios+=("${2:?--scenario needs a value}"); shift 2 ;;
    --days) days=${2:?--days needs a value}; shift 2 ;;
    *) die "unknown argument $1" ;;
  esac
done
[[ "$days" =~ ^[1-9][0-9]*$ ]] || die "--days: '$days' is not a positive whole number"
command -v openssl >/dev/null || die "openssl not found (deploy/tacit setup installs it)"
need() { [ -x "$BIN/$1" ] || die "$BIN/$1 not built (run deploy/tacit setup)"; }
need tacit-access

if [ -z "$robots" ]; then
  need tacit-sim
  ((${#scenarios[@]})) || scenarios=("$ROOT"/deploy/scenarios/*.yaml)
  ids=()
  for s in "${scenarios[@]}"; do
    [ -f "$s" ] || die "--scenario: $s: no such file"
    out=$("$BIN/tacit-sim" --scenario "$s" --print-robots) || exit $?
    while read -r id _; do [ -n "$id" ] && ids+=("$id"); done <<<"$out"
  done
  robots=$(printf '%s\n' "${ids[@]}" | sort -u | paste -sd, -)
fi
identities=$("$BIN/tacit-access" identities --robots "$robots") || exit $?

mkdir -p "$DIR/identities"
chmod 755 "$DIR"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

new_key() { (umask 077 && openssl genpkey -algorithm EC -pkeyopt ec_paramgen_curve:P-256 -out "$1" 2>/dev/null); }
sign() {  # sign <document> <signed>: S/MIME, as Fast DDS's Access-Permissions plugin reads it
  openssl smime -sign -text -in "$1" -out "$2" -signer "$DIR/ca.pem" -inkey "$DIR/ca.key"
}

if [ ! -f "$DIR/ca.pem" ] || [ ! -f "$DIR/ca.key" ]; then
  new_key "$DIR/ca.key"
  cat >"$tmp/ca.cnf" <<'CNF'
[req]
distinguished_name = dn
prompt = no
[dn]
[ca_ext]
basicConstraints = critical, CA:TRUE
keyUsage = critical, digitalSignature, keyCertSign, cRLSign
subjectKeyIdentifier = hash
CNF
  openssl req -new -x509 -sha256 -key "$DIR/ca.key" -subj "/O=Tacit/CN=Tacit CA" -days "$days" \
    -config "$tmp/ca.cnf" -extensions ca_ext -out "$DIR/ca.pem"
  made_ca=1
else
  made_ca=0
fi

# Validity of the permissions: from yesterday (clocks of robots drift), for N days.
not_before=$(date -u -d '-1 day' +%Y-%m-%dT%H:%M:%S)
not_after=$(date -u -d "+$days days" +%Y-%m-%dT%H:%M:%S)

"$BIN/tacit-access" governance >"$DIR/governance.xml"
sign "$DIR/governance.xml" "$DIR/governance.p7s"

cat >"$tmp/leaf.cnf" <<'CNF'
[leaf_ext]
basicConstraints = critical, CA:FALSE
keyUsage = critical, digitalSignature, keyAgreement
CNF
made=()
for name in $identities; do
  d="$DIR/identities/$name"
  mkdir -p "$d"
  if [ ! -f "$d/cert.pem" ] || [ ! -f "$d/key.pem" ] || ((made_ca)); then
    new_key "$d/key.pem"
    subject=$("$BIN/tacit-access" openssl-subject --identity "$name")
    openssl req -new -sha256 -key "$d/key.pem" -subj "$subject" -out "$tmp/$name.csr"
    openssl x509 -req -sha256 -in "$tmp/$name.csr" -CA "$DIR/ca.pem" -CAkey "$DIR/ca.key" \
      -set_serial "0x$(openssl rand -hex 16)" -days "$days" -extfile "$tmp/leaf.cnf" \
      -extensions leaf_ext -out "$d/cert.pem" 2>/dev/null
    made+=("$name")
  fi
  "$BIN/tacit-access" permissions --identity "$name" --not-before "$not_before" \
    --not-after "$not_after" >"$d/permissions.xml"
  sign "$d/permissions.xml" "$d/permissions.p7s"
done

n=$(wc -w <<<"$identities")
printf 'tacit security init: %s: %d identities (%d new%s) for robots %s\n' "$DIR" "$n" \
  "${#made[@]}" "$( ((made_ca)) && echo ", new CA")" "$robots" >&2
