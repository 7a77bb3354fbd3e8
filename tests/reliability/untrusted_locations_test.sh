#!/usr/bin/env bash
# A checkpoint someone hands you cannot choose where a resume writes or what
# it cuts: the location it records (the trajectory's name) or the names it
# holds are rewritten and the checksum recomputed; the resume is refused (exit 2) and the file outside is whole.
. "$(dirname "$0")/lib.sh"
mkdir -p "$out/outside"
echo precious >"$out/outside/precious.txt"
(cd "$out" && "$sixmat" run "$data/calm_outputs.toml" --quiet --plugin-path "$faulty" --steps 10 \
  --out run --checkpoint good.ckpt) || fail "the run exited $?"

# The trajectory's recorded location: the file outside, length 0.
$craft "$out/good.ckpt" "$out/evil.ckpt" "outputs-path=$out/outside/precious.txt"
expect recorded_location 2 "" -- "$sixmat" resume "$out/evil.ckpt" --plugin-path "$faulty" --quiet
# The world it holds names files outside, absolutely or by '..'.
$craft "$out/good.ckpt" "$out/absolute.ckpt" \
  "world-replace=trajectory = \"calm.xyz\"|trajectory = \"$out/outside/precious.txt\""
expect absolute_name 2 "is absolute" -- "$sixmat" resume "$out/absolute.ckpt" --plugin-path "$faulty" --quiet
$craft "$out/good.ckpt" "$out/dotdot.ckpt" \
  "world-replace=trajectory = \"calm.xyz\"|trajectory = \"../outside/precious.txt\""
expect dotdot_name 2 "leaves the output folder" -- "$sixmat" resume "$out/dotdot.ckpt" --plugin-path "$faulty" --quiet

# The --out it keeps as a hint is a message only, and checked as input: an
# absolute folder or one through '..' is refused.
for hint in absolute:/etc dotdot:../outside; do
  $craft "$out/good.ckpt" "$out/hint.ckpt" "out-hint=${hint#*:}"
  expect "hint_${hint%%:*}" 2 "its output folder hint is not a relative folder name" -- \
    "$sixmat" resume "$out/hint.ckpt" --plugin-path "$faulty" --quiet
done
[ "$(cat "$out/outside/precious.txt")" = precious ] || fail "the file outside was changed"
[ "$(ls "$out/outside")" = precious.txt ] || fail "files were written outside: $(ls "$out/outside")"
# The good checkpoint still resumes, into the run's own folder.
expect good 0 "" -- "$sixmat" resume "$out/good.ckpt" --plugin-path "$faulty" --quiet --out "$out/run"
finish
