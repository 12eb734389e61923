#!/usr/bin/env bash
# tools/spy on a virtual display (Xvfb): lcm-spy starts with the naowalk type jar and finds its 5
# types, and --log replays the log into the URL at simulated speed (an lcm-logger on the same URL
# records every event, spread over the log's simulated time span).
# Usage: spy_test.sh ROOT BUILD LOG EVENTS SPAN_MS
set -euo pipefail
root="$1" build="$2" log="$3" events="$4" span_ms="$5"
work="$(mktemp -d)"
url="udpm://239.255.76.67:$((7800 + $$ % 1000))?ttl=0"  # own port: parallel runs do not mix
pids=()
cleanup() {
  local pid
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  wait 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT
fail() { echo "spy_test: $*" >&2; sed 's/^/  spy: /' "$work/spy.out" >&2 || true; exit 1; }

exec 3>"$work/display"
Xvfb -displayfd 3 -screen 0 1024x768x24 -nolisten tcp >"$work/xvfb.out" 2>&1 &
pids+=($!)
for _ in $(seq 50); do [[ -s "$work/display" ]] && break; sleep 0.1; done
[[ -s "$work/display" ]] || fail "Xvfb did not start"
export DISPLAY=":$(head -n1 "$work/display")"

lcm-logger --lcm-url="$url" -f "$work/replayed.lcmlog" >/dev/null 2>&1 &
logger_pid=$!
pids+=("$logger_pid")
NAOWALK_BUILD="$build" "$root/tools/spy" --url "$url" --log "$log" >"$work/spy.out" 2>&1 &
spy_pid=$!
pids+=("$spy_pid")
# lcm-spy scans its type jar while the replay starts: on a loaded machine it says what it found
# seconds after tools/spy says "replaying", so both are waited for (30 s at most).
for _ in $(seq 300); do
  grep -q "replaying" "$work/spy.out" && grep -q "Found 6 LCM types" "$work/spy.out" && break
  kill -0 "$spy_pid" 2>/dev/null || fail "tools/spy exited early"
  sleep 0.1
done
grep -q "replaying" "$work/spy.out" || fail "tools/spy did not start the replay"
grep -q "Found 6 LCM types" "$work/spy.out" || fail "lcm-spy did not find the 6 naowalk types"
sleep "$(( span_ms / 1000 + 2 ))"  # the replay, plus a margin
kill -0 "$spy_pid" 2>/dev/null || fail "tools/spy died during the replay"
kill "$spy_pid"
wait "$spy_pid" 2>/dev/null || true
kill -INT "$logger_pid"
wait "$logger_pid" 2>/dev/null || true
if grep -q -E "Exception|Error" "$work/spy.out"; then fail "lcm-spy reported an error"; fi
if pgrep -f "lcm-logplayer --lcm-url=$url" >/dev/null; then fail "lcm-logplayer outlived tools/spy"; fi

"$build/venv/bin/python" - "$work/replayed.lcmlog" "$events" "$span_ms" <<'PY'
import sys
import lcm
path, want_events, span_s = sys.argv[1], int(sys.argv[2]), float(sys.argv[3]) / 1000
events = list(lcm.EventLog(path, "r"))
if len(events) != want_events:
    sys.exit("spy_test: the replay delivered %d events, the log has %d" % (len(events), want_events))
# Received stamps are the wall clock: the replay is paced by the log's simulated timestamps.
received_span_s = (events[-1].timestamp - events[0].timestamp) / 1e6
if not 0.9 * span_s <= received_span_s <= span_s + 0.5:
    sys.exit("spy_test: replay took %.3f s, the log spans %.3f s" % (received_span_s, span_s))
print("spy_test: %d events replayed over %.3f s (log: %.3f s)" % (len(events), received_span_s, span_s))
PY
