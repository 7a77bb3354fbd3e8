#!/usr/bin/env bash
# A run with a relative --out and its checkpoint elsewhere: a resume without
# --out finds none of its files beside the checkpoint and says where the run
# wrote them, suggesting --out there; that resume then goes on. A run with an
# absolute --out keeps no hint (the plain message).
# usage: checkpoint_out_hint_test.sh SIXMAT WORLD OUTDIR
set -u
sixmat=$1 world=$2 out=$3
rm -rf "$out" && mkdir -p "$out/ck" && cd "$out" || exit 1
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

"$sixmat" run "$world" --quiet --steps 100 --out o --checkpoint ck/run.ckpt || { echo "FAIL: the run exited $?"; exit 1; }
"$sixmat" resume ck/run.ckpt --quiet --steps 200 >hint.out 2>hint.err
status=$?
[ "$status" -eq 2 ] || fail "resume without --out: exit $status, expected 2"
grep -qF "the run wrote them with --out o, relative to the folder it ran in; resume from that folder with --out o," hint.err \
  || { fail "the message names no --out o"; cat hint.err; }
[ ! -e ck/worms.xyz ] || fail "the refused resume wrote a file beside the checkpoint"
"$sixmat" resume ck/run.ckpt --quiet --steps 200 --out o || fail "resume with --out o exited $?"
[ -s o/worms.xyz ] || fail "o/worms.xyz is missing"

"$sixmat" run "$world" --quiet --steps 100 --out "$PWD/abs" --checkpoint ck/abs.ckpt || fail "the absolute run exited $?"
"$sixmat" resume ck/abs.ckpt --quiet --steps 200 >abs.out 2>abs.err
grep -qF "the trajectory to continue is missing" abs.err || { fail "absolute --out: not the plain message"; cat abs.err; }
if grep -qF "the run wrote them" abs.err; then fail "absolute --out was kept as a hint"; fi

[ "$failures" -eq 0 ] && echo "ok: the resume names the run's --out" || exit 1
