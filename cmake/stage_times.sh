#!/usr/bin/env bash
# Wall time and CPU time of each stage of make demo and make test, so that a user sees where the
# time goes. The CPU time (user + system of the stage's waited-for processes, children_cpu below)
# does not depend on what else the machine runs, the wall time does.
#
#   stage_times.sh start LOG                 a new log: the time the command started
#   stage_times.sh run LOG NAME COMMAND...   run COMMAND; when it succeeds, append NAME, its wall
#                                            nanoseconds and its CPU seconds
#   stage_times.sh table LOG [OUT [COMMAND]] the table of LOG and the total since start, on stdout
#                                            (and as Markdown to OUT, written to a temporary name first,
#                                            headed "Stage times of COMMAND", make demo by default)
#
# Plain bash and awk: the first stage installs Python itself on a fresh machine.
set -euo pipefail

now() { date +%s%N; }

# The CPU seconds (user + system) of this shell's finished, waited-for children so far: the fields
# cutime and cstime of /proc/<this shell>/stat, in clock ticks ($$ is this shell in a subshell too).
children_cpu() {
  awk -v tick="$(getconf CLK_TCK)" '{ sub(/^.*\) /, ""); printf "%.2f", ($14 + $15) / tick }' "/proc/$$/stat"
}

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
    t0=$(now) cpu0=$(children_cpu)
    "$@"
    t1=$(now) cpu1=$(children_cpu)
    printf '%s\t%s\t%s\n' "$name" "$(( t1 - t0 ))" "$(awk -v a="$cpu0" -v b="$cpu1" 'BEGIN { printf "%.1f", b - a }')" >> "$log"
    ;;
  table)
    out=${1:-} title=${2:-make demo}
    table=$(awk -F '\t' -v end="$(now)" -v cores="$(nproc)" -v load="$(cut -d ' ' -f 1 /proc/loadavg)" '
      function clock(ns,   s) { s = ns / 1e9; return s < 60 ? sprintf("%.1f s", s) : sprintf("%d min %02d s", s / 60, s % 60) }
      $1 == "start" { start = $2; next }
      { names[++n] = $1; times[n] = $2; cpu[n] = $3; total_cpu += $3 }
      END {
        print "| stage | wall time | CPU time |"
        print "|---|--:|--:|"
        for (k = 1; k <= n; k++) printf "| %s | %s | %s |\n", names[k], clock(times[k]), cpu[k] == "" ? "" : clock(cpu[k] * 1e9)
        if (start) printf "| **total** | **%s** | **%s** |\n", clock(end - start), clock(total_cpu * 1e9)
        printf "\n%d cores, load average %s at the end. CPU time: user + system of the stage'"'"'s processes.\n", cores, load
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
