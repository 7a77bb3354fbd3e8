#!/usr/bin/env bash
# The file floor under every door (docs/command_line.md section 5): no
# output of `sweep`, `view` or a run's --dump-state/--checkpoint goes through
# a link or replaces a FIFO; a FIFO named as a sweep file, a state file or a
# trajectory is refused at once, not waited on; names that leave --out are
# errors at their file:line:col before any run; a sweep takes the output
# folder's lock; a trajectory's count line is checked against the file's
# size before anything is allocated; every --threads takes 0 to 256.
. "$(dirname "$0")/lib.sh"
mkdir -p "$out/outside" "$out/out"
echo precious >"$out/outside/precious.txt"
unchanged() { [ "$(cat "$out/outside/precious.txt")" = precious ] || fail "$1: the file outside was written"; }
cat >"$out/calm.toml" <<'TOML'
[simulation]
steps = 3
threads = 1

[[entity]]
name = "calm"
plugin = "faulty"
fault = "none"
TOML
# `run ARGS` and `sweep ARGS` as commands (expect runs them under timeout).
printf '#!/bin/sh\nexec "%s" run "%s" --quiet --plugin-path "%s" "$@"\n' "$sixmat" "$out/calm.toml" "$faulty" >"$out/run"
printf '#!/bin/sh\nexec "%s" sweep "$@" --quiet --jobs 1 --plugin-path "%s"\n' "$sixmat" "$faulty" >"$out/sweep"
chmod +x "$out/run" "$out/sweep"
run="$out/run" sweep="$out/sweep"

# --- --dump-state and --checkpoint: a FIFO or a link is refused, left as it is ----------
mkfifo "$out/fifo"
ln -s "$out/outside/precious.txt" "$out/link.csv"
expect dump_fifo 2 "is a FIFO, not a regular file" -- "$run" --out "$out/r1" --dump-state "$out/fifo"
[ -p "$out/fifo" ] || fail "dump_fifo: the FIFO was replaced"
expect dump_link 2 "is a symbolic link, not a regular file" -- "$run" --out "$out/r2" --dump-state "$out/link.csv"
[ -L "$out/link.csv" ] || fail "dump_link: the link was replaced"
expect checkpoint_fifo 2 "is a FIFO, not a regular file" -- "$run" --out "$out/r3" --checkpoint "$out/fifo"
[ -p "$out/fifo" ] || fail "checkpoint_fifo: the FIFO was replaced"
unchanged dump_link

# --- sweep: table, plots and dumps never through a link ------------------------------------
sweep_file() {  # NAME TABLE PLOT [EXTRA]: a sweep of three runs of calm.toml
  printf '[sweep]\nworld = "calm.toml"\n%s\n[[vary]]\nkey = "simulation.steps"\nvalues = [1, 2, 3]\n[output]\ntable = "%s"\n' \
    "${4:-}" "$2" >"$out/$1.toml"
  [ -n "$3" ] && printf '[[plot]]\nx = "simulation.steps"\ny = "wall_time"\nfile = "%s"\n' "$3" >>"$out/$1.toml"
  return 0
}
mkdir -p "$out/s1"
ln -s ../outside/precious.txt "$out/s1/table.csv"
sweep_file table_link table.csv ""
expect sweep_table_link 2 "s1/table.csv is a symbolic link (to ../outside/precious.txt)" -- "$sweep" "$out/table_link.toml" --out "$out/s1"
unchanged sweep_table_link
mkdir -p "$out/s2"
ln -s ../outside "$out/s2/escape"
sweep_file plot_link t.csv escape/p.png
expect sweep_plot_link 2 "s2/escape is a symbolic link (to ../outside)" -- "$sweep" "$out/plot_link.toml" --out "$out/s2"
[ -e "$out/s2/t.csv" ] && fail "sweep_plot_link: the runs were made before the plot's name was refused"
[ "$(ls "$out/outside")" = precious.txt ] || fail "sweep_plot_link: files were written outside"
mkdir -p "$out/s3" "$out/dumps"
ln -s ../outside/precious.txt "$out/dumps/run_0.csv"
sweep_file dumps t.csv ""
expect sweep_dump_link 2 "run_0.csv is a symbolic link" -- "$sweep" "$out/dumps.toml" --out "$out/s3" --dump-dir "$out/dumps"
[ -L "$out/dumps/run_0.csv" ] || fail "sweep_dump_link: the link was replaced"
unchanged sweep_dump_link

# --- sweep: names that leave --out, a bad plot name, --out under a file --------------------
sweep_file dotdot ../t.csv ""
expect sweep_table_dotdot 2 "dotdot.toml:8:9: output path '../t.csv' leaves the output folder" -- "$sweep" "$out/dotdot.toml" --out "$out/s4"
sweep_file plot_dotdot t.csv ../p.png
expect sweep_plot_dotdot 2 "plot_dotdot.toml:12:8: output path '../p.png' leaves the output folder" -- \
  "$sweep" "$out/plot_dotdot.toml" --out "$out/s5"
[ -e "$out/s5/t.csv" ] && fail "sweep_plot_dotdot: the runs were made before the plot's name was refused"
echo text >"$out/afile"
sweep_file plain t.csv ""
expect sweep_out_under_file 2 "afile/sub: cannot create the output folder: $out/afile is a file, not a folder" -- \
  "$sweep" "$out/plain.toml" --out "$out/afile/sub"
sweep_file empty_key t.csv "" 'set = { "" = 1 }'
expect sweep_empty_set_key 2 "empty_key.toml:3:9: 'set' keys are paths into the world" -- "$sweep" "$out/empty_key.toml" --out "$out/s6"

# --- sweep: the output folder's lock, as a run takes it ------------------------------------
mkdir -p "$out/s7"
echo "metrics of a running run" >"$out/s7/t.csv"
exec 9>"$out/s7/.sixmat.lock"  # held here as a running run holds it
flock 9
expect sweep_locked 2 "is in use by another sixmat run" -- "$sweep" "$out/plain.toml" --out "$out/s7"
exec 9>&-
[ "$(cat "$out/s7/t.csv")" = "metrics of a running run" ] || fail "sweep_locked: the running run's file was cut"
expect sweep_plain 0 "" -- "$sweep" "$out/plain.toml" --out "$out/s8"
[ "$(wc -l <"$out/s8/t.csv")" -eq 4 ] || fail "sweep_plain: the table lacks its rows"

# --- FIFOs as inputs: refused at once ------------------------------------------------------
mkfifo "$out/sweep_fifo.toml" "$out/traj.xyz"
expect sweep_file_fifo 2 "it is a pipe (FIFO), not a regular file" -- "$sweep" "$out/sweep_fifo.toml" --out "$out/s9"
sed 's/^fault = "none"/fault = "none"\nstate = "fifo"/' "$out/calm.toml" >"$out/state_fifo.toml"
expect state_fifo_world 2 "(cannot read the state file: it is a pipe (FIFO), not a regular file)" -- \
  "$sixmat" run "$out/state_fifo.toml" --quiet --plugin-path "$faulty" --out "$out/r5"
expect view_fifo 2 "it is a pipe (FIFO), not a regular file" -- "$sixmat" view "$out/traj.xyz" --quiet -o "$out/v.html"
expect render_fifo 2 "it is a pipe (FIFO), not a regular file" -- "$sixmat" render "$out/traj.xyz" --out "$out/v.png"

# --- trajectories: a file that names itself as its terrain; a count line that lies ---------
printf '1\nProperties=species:S:1:pos:R:3 terrain_file=self.xyz\nX 0 0 0\n' >"$out/self.xyz"
expect view_self_terrain 0 "" -- "$sixmat" view "$out/self.xyz" --quiet -o "$out/self.html"
printf '300000000\nProperties=species:S:1:pos:R:3\nX 0 0 0\n' >"$out/liar.xyz"
limit=""
[ -z "${SIXMAT_SANITIZED:-}" ] && limit="ulimit -v 2000000;"
expect view_count_line 2 "claims 300000000 particle rows; the file has only" -- \
  bash -c "$limit exec \"\$0\" view \"\$1\" --quiet -o \"\$2\"" "$sixmat" "$out/liar.xyz" "$out/liar.html"

# --- the viewer page's temporary: links planted under guessable names ----------------------
next=$(sh -c 'echo $$')
for n in $(seq "$next" $((next + 200))); do ln -s ../outside/precious.txt "$out/out/page.html.tmp$n"; done
cp "$out/self.xyz" "$out/out/self.xyz"
expect view_planted 0 "" -- "$sixmat" view "$out/out/self.xyz" --quiet -o "$out/out/page.html"
unchanged view_planted
ln -s ../outside/precious.txt "$out/out/linked.html"
expect view_page_link 2 "is a symbolic link, not a regular file" -- "$sixmat" view "$out/self.xyz" --quiet -o "$out/out/linked.html"
unchanged view_page_link

# --- a replicate started from its own dump: each copy gets its own rows (the file read once) ---
cat >"$out/crowd.toml" <<'TOML'
[simulation]
steps = 2
threads = 1

[[entity]]
name = "calm"
plugin = "faulty"
fault = "none"
replicate = { count = [5, 1, 4], offset = [3.0, 0.0, 3.0] }
TOML
sed 's/^fault = "none"/fault = "none"\nstate = "crowd.csv"/' "$out/crowd.toml" >"$out/crowd_again.toml"
expect replicate_dump 0 "" -- "$sixmat" run "$out/crowd.toml" --quiet --plugin-path "$faulty" --out "$out/r7" \
  --dump-state "$out/crowd.csv"
expect replicate_from_dump 0 "" -- "$sixmat" run "$out/crowd_again.toml" --quiet --plugin-path "$faulty" \
  --out "$out/r8" --steps 0 --dump-state "$out/crowd_back.csv"
cmp -s "$out/crowd.csv" "$out/crowd_back.csv" || fail "replicate_from_dump: the copies do not start from their own rows"

# --- every --threads: 0 to 256 ---------------------------------------------------------------
expect serve_threads 2 "--threads must be a whole number from 0 to 256, not '1000'" -- \
  "$sixmat" serve "$out/calm.toml" --plugin-path "$faulty" --threads 1000 --port 0
expect view_threads 2 "--threads must be a whole number from 0 to 256, not '1000'" -- \
  "$sixmat" view "$out/calm.toml" --quiet --plugin-path "$faulty" --threads 1000 -o "$out/t.html"
expect run_threads_negative 2 "--threads must be a whole number from 0 to 256, not '-1'" -- "$run" --out "$out/r6" --threads -1
finish
