#!/usr/bin/env bash
# The API's real clients against a running server (README "Clients"):
#   ts-drift    clients/typescript/src/schema.d.ts is what openapi-typescript makes of openapi/openapi.json
#   ts-types    tsc --noEmit --strict over the typed client and its example
#   ts-example  examples/governing.ts posts the paper case and prints one line per cargo item
#   python      openapi-python-client generates a client (temp dir) with one module per operation,
#               and that client posts every example body and parses each 200 (clients/python/check_client.py)
#   swagger     Swagger UI at /docs/, in headless chromium: every POST's Execute reaches its own path, 200
#
#   bash scripts/check-clients.sh [PORT|BASE_URL]
#
# With a PORT or URL it uses the server already listening there; with none it starts
# ./target/debug/seafast on 127.0.0.1:18090 (build it first). It installs what is missing:
# Debian's chromium (apt-get, as root), the npm packages from the committed locks (npm ci), and
# the pinned Python packages into clients/python/.venv. Every check runs even when one fails;
# the script exits 1 if any failed.
set -uo pipefail
cd "$(dirname "$0")/.."
root=$PWD

log() { printf 'clients: %s\n' "$*"; }
die() { printf 'clients: ERROR %s\n' "$*" >&2; exit 1; }

work=$(mktemp -d "${TMPDIR:-/tmp}/seafast-clients.XXXXXX")
server=
cleanup() {
  [ -n "${server}" ] && kill "${server}" 2>/dev/null
  rm -rf "${work}"
}
trap cleanup EXIT

# --- the server ------------------------------------------------------------------------------
arg=${1:-}
case "${arg}" in
  '') port=18090
      [ -x ./target/debug/seafast ] || die "no ./target/debug/seafast: run 'cargo build', or pass the PORT or URL of a running server"
      ./target/debug/seafast serve --listen "127.0.0.1:${port}" 2>"${work}/server.log" &
      server=$!
      base="http://127.0.0.1:${port}" ;;
  *[!0-9]*) base=${arg%/} ;;
  *) base="http://127.0.0.1:${arg}" ;;
esac
up=
for _ in $(seq 1 100); do
  if curl -fsS "${base}/healthz" >/dev/null 2>&1; then up=1; break; fi
  sleep 0.2
done
[ -n "${up}" ] || die "no server answers ${base}/healthz"
log "server ${base}"

# --- installs ----------------------------------------------------------------------------------
step_start=$SECONDS
export CHROMIUM=${CHROMIUM:-/usr/bin/chromium}
if [ ! -x "${CHROMIUM}" ]; then
  [ "$(id -u)" = 0 ] || die "${CHROMIUM} is missing: install Debian's chromium (apt-get install chromium) or set CHROMIUM"
  log "installing Debian's chromium"
  { apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium >/dev/null; } \
    || die "apt-get install chromium failed"
fi
for dir in clients/typescript clients/swagger; do
  (cd "${dir}" && npm ci --no-audit --no-fund --loglevel=error >"${work}/npm.log" 2>&1) \
    || { cat "${work}/npm.log" >&2; die "npm ci in ${dir} failed"; }
done
venv=${CLIENTS_VENV:-${root}/clients/python/.venv}
stamp="${venv}/.requirements.sha256"
want=$(sha256sum clients/python/requirements.txt | cut -d' ' -f1)
if [ ! -x "${venv}/bin/python" ] || [ "$(cat "${stamp}" 2>/dev/null)" != "${want}" ]; then
  rm -rf "${venv}"
  python3 -m venv "${venv}" || die "python3 -m venv ${venv} failed"
  "${venv}/bin/pip" install --disable-pip-version-check -q -r clients/python/requirements.txt >"${work}/pip.log" 2>&1 \
    || { cat "${work}/pip.log" >&2; die "pip install -r clients/python/requirements.txt failed"; }
  echo "${want}" >"${stamp}"
fi
log "installs ready ($((SECONDS - step_start)) s)"

# --- the checks ----------------------------------------------------------------------------------
passed=0
failed=()
# check NAME HINT CMD...: runs CMD, its output indented; records NAME as passed or failed.
check() {
  local name=$1 hint=$2 t0=$SECONDS
  shift 2
  log "--- ${name}"
  if "$@" 2>&1 | sed 's/^/  /'; [ "${PIPESTATUS[0]}" = 0 ]; then
    log "${name}: ok ($((SECONDS - t0)) s)"
    passed=$((passed + 1))
  else
    log "${name}: FAILED ($((SECONDS - t0)) s): ${hint}"
    failed+=("${name}")
  fi
}

ts_drift() {
  cd "${root}/clients/typescript" || return 1
  npx --no-install openapi-typescript ../../openapi/openapi.json --output "${work}/schema.d.ts" >"${work}/generate.log" 2>&1 \
    || { cat "${work}/generate.log"; return 1; }
  diff -u src/schema.d.ts "${work}/schema.d.ts" | head -n 80
  [ "${PIPESTATUS[0]}" = 0 ]
}

ts_types() {
  cd "${root}/clients/typescript" && timeout 180 npx --no-install tsc --noEmit --strict -p tsconfig.json
}

ts_example() {
  cd "${root}/clients/typescript" || return 1
  local ids got
  ids=$(node -e 'for (const c of require(process.argv[1]).cargo) console.log(c.id)' \
    "${root}/openapi/examples/paper-21000teu.json") || return 1
  timeout 60 npx --no-install tsx examples/governing.ts "${base}" >"${work}/governing.out" || return 1
  cat "${work}/governing.out"
  # <cargo_id> <pass|fail> <trend> <label> <utilization> <unit>, or <cargo_id> <pass|fail> none
  if grep -Evq '^[^ ]+ (pass|fail) ([a-z_]+ [^ ]+ ([0-9.-]+|n/a) (kN|kN·m)|none)$' "${work}/governing.out"; then
    echo "a line is not '<cargo_id> <pass|fail> <trend> <label> <utilization> <unit>', e.g.:"
    grep -Ev '^[^ ]+ (pass|fail) ([a-z_]+ [^ ]+ ([0-9.-]+|n/a) (kN|kN·m)|none)$' "${work}/governing.out" | head -1
    return 1
  fi
  got=$(cut -d' ' -f1 "${work}/governing.out")
  [ "${got}" = "${ids}" ] || { echo "cargo ids printed: ${got//$'\n'/ }; in the request: ${ids//$'\n'/ }"; return 1; }
}

python_client() {
  local out="${work}/python"
  mkdir -p "${out}"
  # --fail-on-warning: a schema the generator cannot express is a finding, not a silent gap.
  PATH="${venv}/bin:${PATH}" timeout 120 "${venv}/bin/openapi-python-client" generate \
    --path "${root}/openapi/openapi.json" --config "${root}/clients/python/generator-config.yaml" \
    --meta none --fail-on-warning --output-path "${out}/seafast_client" || return 1
  timeout 120 "${venv}/bin/python" "${root}/clients/python/check_client.py" "${out}" "${base}"
}

swagger() {
  cd "${root}/clients/swagger" && timeout 240 node check.mjs "${base}"
}

check ts-drift "clients/typescript/src/schema.d.ts is not what openapi/openapi.json gives: run 'npm run generate' in clients/typescript and commit it" ts_drift
check ts-types "the typed client or examples/governing.ts does not compile against src/schema.d.ts: a field they use (summary[].verdict, summary[].governing.trend, ...) was renamed or removed?" ts_types
check ts-example "examples/governing.ts did not print '<cargo_id> <pass|fail> <trend> ...' once per cargo item of openapi/examples/paper-21000teu.json" ts_example
check python "the Python client generated from openapi/openapi.json lacks an operation's module, or does not carry an example, or does not parse a 200" python_client
check swagger "Swagger UI at ${base}/docs/ did not send every POST's example to its own path with a 200" swagger

log "${passed} passed, ${#failed[@]} failed"
if [ "${#failed[@]}" -gt 0 ]; then
  log "failed: ${failed[*]}"
  exit 1
fi
