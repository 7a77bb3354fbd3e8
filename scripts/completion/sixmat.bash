# bash completion of sixmat (docs/command_line.md section 6):
# subcommands, each subcommand's options, and world (.toml), checkpoint
# (.ckpt) and output file names where they are expected. Installed to
# share/bash-completion/completions/sixmat, where bash-completion finds it;
# or `source` it from ~/.bashrc. tests/apps/completion_test.sh checks that it
# offers every option of every subcommand's -h.

_sixmat_commands="run resume check plugins render bench view serve sweep conform new-plugin"

# The options of each subcommand, as its -h lists them.
_sixmat_options() {
  case $1 in
    run) echo "--steps --threads --out --plugin-path --set --dump-state --checkpoint --checkpoint-every
               --allow-any-path --per-entity --quiet --help" ;;
    resume) echo "--steps --more-steps --threads --out --world --checkpoint --checkpoint-every --plugin-path
                  --dump-state --allow-any-path --per-entity --quiet --help" ;;
    check) echo "--plugin-path --set --out --allow-any-path --per-entity --help" ;;
    plugins) echo "--plugin-path --help" ;;
    render) echo "--out --world --metrics --view --yaw --pitch --zoom --centre --fit --scale --size --frame
                  --frames --every --max-frames --fps --keep-frames --steps --title --no-annotations
                  --no-legend --no-terrain --no-track --plugin-path --set --quiet --help" ;;
    view) echo "--out --steps --every --threads --title --plugin-path --quiet --help" ;;
    serve) echo "--port --bind --steps --threads --speed --paused --plugin-path --help" ;;
    sweep) echo "--out --jobs --list --dump-state --dump-dir --set --plugin-path --allow-any-path --quiet --help" ;;
    bench) echo "--help" ;;
    bench-accuracy) echo "--name --out --steps --max-substeps --replot --plugin-path --help" ;;
    bench-stability) echo "--name --out --steps --stretch --replot --plugin-path --help" ;;
    conform) echo "--plugin-path --set --help" ;;
    new-plugin) echo "--build --test-dir --help" ;;
  esac
}

_sixmat() {
  local cur=${COMP_WORDS[COMP_CWORD]} prev=""
  [ "$COMP_CWORD" -gt 0 ] && prev=${COMP_WORDS[COMP_CWORD - 1]}
  COMPREPLY=()
  if [ "$COMP_CWORD" -le 1 ]; then
    if [[ $cur == -* ]]; then
      mapfile -t COMPREPLY < <(compgen -W "--help --version --python-path" -- "$cur")
    else
      mapfile -t COMPREPLY < <(compgen -W "$_sixmat_commands" -- "$cur")
    fi
    return 0
  fi
  local command=${COMP_WORDS[1]}
  if [ "$command" = bench ]; then
    if [ "$COMP_CWORD" -eq 2 ] && [[ $cur != -* ]]; then
      mapfile -t COMPREPLY < <(compgen -W "accuracy stability" -- "$cur")
      return 0
    fi
    case ${COMP_WORDS[2]} in accuracy | stability) command=bench-${COMP_WORDS[2]} ;; esac
  fi
  # The value of the option before the cursor.
  case $prev in
    --out | -o | --plugin-path | -p | --dump-dir | --test-dir)
      mapfile -t COMPREPLY < <(compgen -d -- "$cur")
      return 0 ;;
    --world)
      mapfile -t COMPREPLY < <(compgen -f -X '!*.toml' -- "$cur"; compgen -d -- "$cur")
      return 0 ;;
    --checkpoint)
      mapfile -t COMPREPLY < <(compgen -f -X '!*.ckpt' -- "$cur"; compgen -d -- "$cur")
      return 0 ;;
    --dump-state | --metrics)
      mapfile -t COMPREPLY < <(compgen -f -- "$cur")
      return 0 ;;
    --steps | -n | --more-steps | --threads | -t | --checkpoint-every | --set | -s | --jobs | --port | --bind | \
      --speed | --every | --max-frames | --fps | --frame | --frames | --title | --size | --yaw | --pitch | \
      --zoom | --centre | --scale | --view | --name | --max-substeps | --stretch | --build)
      return 0 ;;  # a value of the user's own
  esac
  if [[ $cur == -* ]]; then
    mapfile -t COMPREPLY < <(compgen -W "$(_sixmat_options "$command")" -- "$cur")
    return 0
  fi
  case $command in
    resume) mapfile -t COMPREPLY < <(compgen -f -X '!*.ckpt' -- "$cur"; compgen -d -- "$cur") ;;
    run | check | serve | sweep | bench-*) mapfile -t COMPREPLY < <(compgen -f -X '!*.toml' -- "$cur"; compgen -d -- "$cur") ;;
    render | view)
      mapfile -t COMPREPLY < <(for x in toml xyz csv; do compgen -f -X "!*.$x" -- "$cur"; done; compgen -d -- "$cur") ;;
  esac
  return 0
}

complete -o filenames -F _sixmat sixmat
