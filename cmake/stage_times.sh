#!/usr/bin/env bash
# Wall time of each stage of make demo and make test, so that a user sees where the time goes.
#
#   stage_times.sh start LOG                 a new log: the time the command started
#   stage_times.sh run LOG NAME COMMAND...   run COMMAND; when it succeeds, append NAME and its seconds
#   stage_times.sh table LOG [OUT [COMMAND]] the table of LOG and the total since start, on stdout
#                                            (and as Markdown to OUT, written to a temporary name first,
#                                            headed "Stage times of COMMAND", make demo by default)
#
# Plain bash and awk: the first stage installs Python itself on a fresh machine.
set -euo pipefail

now() { date +%s%N; }

command=$1 log=$2
shift 2
case $command in
  start)
    mkdir -p "$(dirname "$log")"
    printf 'start\t%s\n' "$(now)" > "$log"
    ;;
  run)
    name=$1
    shift
    t0=$(now)
    "$@"
    printf '%s\t%s\n' "$name" "$(( $(now) - t0 ))" >> "$log"
    ;;
  table)
    out=${1:-} title=${2:-make demo}
    table=$(awk -F '\t' -v end="$(now)" -v cores="$(nproc)" -v load="$(cut -d ' ' -f 1 /proc/loadavg)" '
      function clock(ns,   s) { s = ns / 1e9; return s < 60 ? sprintf("%.1f s", s) : sprintf("%d min %02d s", s / 60, s % 60) }
      $1 == "start" { start = $2; next }
      { names[++n] = $1; times[n] = $2 }
      END {
        print "| stage | wall time |"
        print "|---|--:|"
        for (k = 1; k <= n; k++) printf "| %s | %s |\n", names[k], clock(times[k])
        if (start) printf "| **total** | **%s** |\n", clock(end - start)
        printf "\n%d cores, load average %s at the end.\n", cores, load
      }' "$log")
    echo "$table"
    if [ -n "$out" ]; then
      mkdir -p "$(dirname "$out")"
      printf '# Stage times of %s\n\n%s\n' "$title" "$table" > "$out.tmp"
      mv "$out.tmp" "$out"
    fi
    ;;
  *)
    echo "stage_times.sh: unknown command $command (start, run or table)" >&2
    exit 2
    ;;
esac
