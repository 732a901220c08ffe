#!/usr/bin/env bash
# Regenerates docs/cli.md from the help of the built `whet` (build/ by default).
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${1:-build/apps/whet/whet}
w() { (exec -a whet "$bin" "$@"); }
{
  echo "# whet command-line reference"
  echo
  echo "Generated from \`whet --help\` and \`whet COMMAND --help\` by \`scripts/make_cli_doc.sh\`."
  echo "Exit codes: 0 success, 1 the job failed (one line on stderr naming the file), 2 bad usage."
  echo "Every command that writes takes its output as \`-o PATH\`; outputs are written to a"
  echo "temporary file in the same folder and renamed, so a failed run leaves no partial file."
  echo
  echo '```'; w --help; echo '```'
  for c in $(w --help | awk '/^Subcommands:/{f=1;next} f && NF{print $1}'); do
    echo; echo "## whet $c"; echo; echo '```'; w "$c" --help; echo '```'
  done
} > docs/cli.md
