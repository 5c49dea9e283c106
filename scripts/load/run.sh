#!/usr/bin/env bash
# Load harness (run by hand, not in CI): drives the release server and a bare axum endpoint
# returning a fixed body of the same size, over loopback, with wrk, at 1, 16, 64 and 256
# connections, for three request sizes. Prints requests/s, p50/p99/p99.9 latency, errors and
# the server's peak RSS.
#
#   bash scripts/load/run.sh            # DURATION=10 by default (seconds per run)
set -euo pipefail
cd "$(dirname "$0")/../.."
duration="${DURATION:-10}"
# The server answers every request within its time limit (10 s by default, a 503 past it); a
# client that gives up sooner measures itself, so wrk waits a little longer than that.
client_timeout="${CLIENT_TIMEOUT_S:-11}"
work="$(mktemp -d)"
trap 'kill $(jobs -p) 2>/dev/null || true; rm -rf "$work"' EXIT

command -v wrk >/dev/null || { apt-get update -qq && apt-get install -y -qq wrk; }
cargo build --release --quiet --bin seafast --example bare

# The three request sizes: one cargo item in one instant case; the paper example; 200 cargo
# items × 24 load cases.
python3 - "$work" <<'PY'
import json, sys
work = sys.argv[1]
paper = json.load(open("openapi/examples/paper-21000teu.json"))
small = {"ship": {}, "cargo": [paper["cargo"][0]],
         "load_cases": [{"id": "heel", "type": "instant", "roll_deg": 20.0}]}
large = dict(paper)
large["cargo"] = []
for index in range(200):
    item = json.loads(json.dumps(paper["cargo"][index % 9]))
    item["id"] = f"item-{index}"
    large["cargo"].append(item)
large["load_cases"] = [{"id": f"heel-{k}", "type": "instant", "roll_deg": k, "pitch_deg": k / 4}
                       for k in range(24)]
for name, body in [("small", small), ("paper", paper), ("large", large)]:
    json.dump(body, open(f"{work}/{name}.json", "w"))
PY

port=18190
bare_port=18191
./target/release/seafast serve --listen "127.0.0.1:${port}" --max-queue 1024 >/dev/null 2>&1 &
server=$!
for _ in $(seq 1 50); do curl -fsS "http://127.0.0.1:${port}/healthz" >/dev/null 2>&1 && break; sleep 0.1; done

echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(free -g | awk '/Mem:/ {print $2}') GiB; wrk ${duration} s per run, timeout ${client_timeout} s"
printf '%-6s %-9s %5s %10s %9s %9s %9s %7s\n' size target conns req/s p50_ms p99_ms p999_ms errors
for size in small paper large; do
  body="$work/$size.json"
  curl -fsS -H 'Content-Type: application/json' --data "@$body" "http://127.0.0.1:${port}/v1/analyses" >"$work/$size.response"
  ./target/release/examples/bare "127.0.0.1:${bare_port}" "$work/$size.response" &
  bare=$!
  sleep 0.3
  for connections in 1 16 64 256; do
    for target in seafast bare; do
      url="http://127.0.0.1:${port}/v1/analyses"
      [ "$target" = bare ] && url="http://127.0.0.1:${bare_port}/"
      threads=$(( connections < 2 ? 1 : 2 ))
      line=$(BODY_FILE="$body" wrk -t"$threads" -c"$connections" -d"${duration}s" --timeout "${client_timeout}s" -s scripts/load/report.lua "$url" | grep '^RESULT')
      eval "${line#RESULT }"
      printf '%-6s %-9s %5d %10s %9s %9s %9s %7s\n' "$size" "$target" "$connections" "$rps" "$p50_ms" "$p99_ms" "$p999_ms" "$errors"
    done
  done
  kill "$bare"; wait "$bare" 2>/dev/null || true
done
echo "seafast peak RSS: $(grep VmHWM /proc/${server}/status | awk '{print $2, $3}')"
