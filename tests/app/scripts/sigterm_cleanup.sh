#!/usr/bin/env bash
# An interrupted run leaves no temporary and no partial output: a Monte Carlo study
# long enough to be interrupted is sent SIGTERM once its temporaries exist; it must end by the
# signal, its temporaries must be gone and neither output may exist. No timing is asserted: the
# script waits for the temporaries to appear (polling), then for the process to end.
#   sigterm_cleanup.sh VIZIR_CLI SCENARIO WORK
set -u
cli=$1 scenario=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
"$cli" simulate "$scenario" --route 0 --monte-carlo 100000 --threads 1 \
  --out "$work/runs.csv" --summary "$work/percentiles.json" 2>"$work/stderr.txt" &
pid=$!
for _ in $(seq 1 6000); do  # the temporaries are created before any computation
  compgen -G "$work/runs.csv.tmp.*" >/dev/null && compgen -G "$work/percentiles.json.tmp.*" >/dev/null && break
  kill -0 "$pid" 2>/dev/null || break
  sleep 0.01
done
if ! kill -0 "$pid" 2>/dev/null; then
  echo "the study ended before it could be interrupted:"; cat "$work/stderr.txt"; exit 1
fi
kill -TERM "$pid"
wait "$pid"; rc=$?
left=$(ls -A "$work" | grep -v '^stderr.txt$')
if [ "$rc" -ne 143 ]; then echo "expected the end by SIGTERM (143), got $rc"; cat "$work/stderr.txt"; exit 1; fi
if [ -n "$left" ]; then echo "left behind after SIGTERM: $left"; exit 1; fi
echo "SIGTERM: exit 143, no temporary and no output left"
