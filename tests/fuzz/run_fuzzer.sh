#!/usr/bin/env bash
# Runs one libFuzzer target for a bounded time over a copy of its corpus, so
# the inputs it discovers stay in the build tree. Writes a one-line summary
# (executions, corpus size) and fails on any finding.
#   run_fuzzer.sh FUZZER SEED_CORPUS WORK_DIR SECONDS SUMMARY_FILE
set -euo pipefail
fuzzer=$1 seeds=$2 work=$3 seconds=$4 summary=$5
name=$(basename "$fuzzer")
rm -rf "$work"
mkdir -p "$work/corpus" "$work/artifacts"
cp "$seeds"/* "$work/corpus/" 2>/dev/null || true
log="$work/fuzz.log"
status=0
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  "$fuzzer" -max_total_time="$seconds" -timeout=30 -rss_limit_mb=4096 -print_final_stats=1 \
  -artifact_prefix="$work/artifacts/" "$work/corpus" >"$log" 2>&1 || status=$?
runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
corpus=$(ls "$work/corpus" | wc -l)
if [ "$status" -ne 0 ]; then
  tail -60 "$log"
  echo "$name: FINDING after ${runs:-?} executions (artifacts in $work/artifacts)" | tee "$summary"
  exit 1
fi
echo "$name: ${runs:-?} executions in ${seconds} s without a finding (corpus ${corpus} inputs)" | tee "$summary"
