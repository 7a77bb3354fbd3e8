#!/usr/bin/env bash
# A run stopped by SIGINT finishes its step, flushes its outputs and exits 130,
# leaving a trajectory of whole frames; a second signal stops it at once, and
# the trajectory still holds whole frames only.
# usage: interrupt_test.sh SIXMAT WORLD OUTDIR
set -u
sixmat=$1 world=$2 out=$3
rm -rf "$out" && mkdir -p "$out"

whole_frames() {  # prints the frame count, or fails on a cut frame
  awk 'BEGIN { need = -1; frames = 0 }
       need < 0 { n = $1 + 0; if ($1 !~ /^[0-9]+$/) { print "bad count line " NR; exit 1 }
                  need = n + 1; next }
       { need--; if (need == 0) { frames++; need = -1 } }
       END { if (need != -1) { print "cut frame at end"; exit 1 } print frames }' "$1"
}

run_and_signal() {  # $1: how many SIGINTs; $2: expected exit status
  local dir="$out/$1" status
  mkdir -p "$dir"
  "$sixmat" run "$world" --steps 100000000 --out "$dir" --quiet &
  local pid=$!
  # Wait until a few frames are on disk.
  for _ in $(seq 100); do
    [ -s "$dir/interrupt.xyz" ] && [ "$(wc -l < "$dir/interrupt.xyz")" -gt 20000 ] && break
    sleep 0.1
  done
  for _ in $(seq "$1"); do kill -INT "$pid"; done
  wait "$pid"; status=$?
  if [ "$status" -ne "$2" ]; then echo "exit status $status, expected $2"; return 1; fi
  local frames
  frames=$(whole_frames "$dir/interrupt.xyz") || { echo "$frames"; return 1; }
  [ "$frames" -ge 2 ] || { echo "only $frames frames"; return 1; }
  echo "$1 signal(s): exit $status, $frames whole frames"
}

run_and_signal 1 130 && run_and_signal 2 130
