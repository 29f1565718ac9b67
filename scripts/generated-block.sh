#!/usr/bin/env bash
# The steps shared by the scripts that write a generated block of a Markdown file between two
# marker lines (scripts/readme-results.sh, scripts/benchmarks-reproduction.sh), which source it.
# Each step names the calling script in its messages.

# Sets `check` from the script's arguments: 1 for --check, 0 for none; exits 2 on any other.
# Usage: block_check_flag <script name> "$@"
block_check_flag() {
  local script=$1
  shift
  check=0
  case "${1:-}" in
    "") ;;
    --check) check=1 ;;
    *) echo "$script: unknown argument '$1' (expected --check)" >&2; exit 2 ;;
  esac
}

# Exits 2 unless <doc> has the marker lines <begin> and <end> (each a whole line), named by <tag>
# as "<tag>:begin/<tag>:end" in the message.
# Usage: require_block_markers <script name> <doc> <begin> <end> <tag>
require_block_markers() {
  if ! grep -qxF "$3" "$2" || ! grep -qxF "$4" "$2"; then
    echo "$1: $2 lacks the $5:begin/$5:end markers" >&2
    exit 2
  fi
}
