#!/usr/bin/env bash
# docs/cli.md kept in step with the program: every subcommand of `imphoton --help` has a usage
# line there ("imphoton NAME ..."), every option its --help lists appears in the page (or, for
# an option with a short form, that form in the subcommand's usage lines), and every option a
# usage line names exists in that subcommand's --help.
# Usage: docs_cli_test.sh IMPHOTON DOCS_CLI_MD
set -euo pipefail
cli="$1" doc="$2"
status=0
subcommands=$("$cli" --help | awk '/^Subcommands:/ {on = 1; next} on && /^  [a-z]/ {print $1}')
[ -n "$subcommands" ] || { echo "no subcommands in '$cli --help'"; exit 1; }
for sub in $subcommands; do
  help=$("$cli" "$sub" --help)
  # The usage lines of this subcommand with their continuation lines (indented, opening with
  # "[" or "-").
  usage=$(awk -v sub_="$sub" '
      $0 ~ "^(mpirun -np N )?imphoton " sub_ "( |$)" {on = 1; print; next}
      on && /^ +[[-]/ {print; next}
      {on = 0}' "$doc")
  if [ -z "$usage" ]; then
    echo "docs/cli.md: no usage line for 'imphoton $sub'"
    status=1
    continue
  fi
  # The options --help lists ("  -o,--output TEXT ...", "  --time FLOAT ...") and short forms.
  listed=$(grep -oE '^ +(-[a-zA-Z],)?--[a-z0-9-]+' <<< "$help" | grep -oE -- '--[a-z0-9-]+$' | sort -u)
  declare -A short=()
  while read -r s l; do short[$l]=$s; done < <(grep -oE '^ +-[a-zA-Z],--[a-z0-9-]+' <<< "$help" | tr ',' ' ')
  for opt in $listed; do
    [ "$opt" = --help ] && continue
    grep -qE -- "${opt}([^a-z0-9-]|$)" "$doc" && continue
    [ -n "${short[$opt]:-}" ] && grep -qE -- "(^|[[ ])${short[$opt]} " <<< "$usage" && continue
    echo "docs/cli.md: imphoton $sub $opt is not described"
    status=1
  done
  unset short
  for opt in $(grep -oE -- '--[a-z0-9-]+' <<< "$usage" | sort -u); do
    grep -qx -- "$opt" <<< "$listed" ||
      { echo "docs/cli.md: the usage of imphoton $sub names $opt, which its --help does not list"; status=1; }
  done
done
[ $status = 0 ] && echo "docs/cli.md matches --help of: $(echo $subcommands)"
exit $status
