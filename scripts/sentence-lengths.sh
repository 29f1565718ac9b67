#!/usr/bin/env bash
# Measures how long the sentences of the committed reports and the README are (issue "The report
# as a document": answers a reader can scan). Prose only: code blocks, table rows, headings and
# HTML comments are left out; a list item counts as prose. A sentence ends at '.', '!', '?' or ':'
# followed by a space or the end of a line, or at the end of a paragraph or list item; a word is a
# run of non-space characters. Prints one line per file group: sentences, median, p90 and max
# words, and how many sentences have more than 40 words.
#
# Usage: scripts/sentence-lengths.sh [FILE ...]   (default: README.md and every committed report.md)
set -euo pipefail
cd "$(dirname "$0")/.."
if [ $# -gt 0 ]; then
  groups=("$@")
else
  groups=(README.md)
  for f in reference/results/*/report/*/report.md; do [ -f "$f" ] && groups+=("$f"); done
fi

# The word count of every sentence of the files given, one per line.
sentence_words() {
  awk '
    function flush(   n, i, words, s, parts) {
      if (para == "") return
      gsub(/[.!?:]([ \t]+|$)/, "&\n", para)
      n = split(para, parts, "\n")
      for (i = 1; i <= n; i++) {
        s = parts[i]
        words = split(s, w, /[ \t]+/)
        if (s ~ /^[ \t]*$/) continue
        if (w[1] == "") words--
        if (words > 0) print words
      }
      para = ""
    }
    /^```/ { flush(); code = !code; next }
    code { next }
    /^<!--/ || /^#/ || /^\|/ { flush(); next }
    /^[ \t]*$/ { flush(); next }
    /^[ \t]*([-*]|[0-9]+\.) / { flush(); sub(/^[ \t]*([-*]|[0-9]+\.) /, ""); para = $0; next }
    { para = (para == "" ? $0 : para " " $0) }
    END { flush() }' "$@"
}

# "sentences median p90 max over40" of the counts on standard input.
summary() {
  sort -n | awk '{ v[NR] = $1; if ($1 > 40) long++ }
    END {
      if (NR == 0) { print "0 - - - 0"; exit }
      m = v[int((NR + 1) / 2)]; p = v[int(0.9 * (NR - 1)) + 1]
      printf "%d %d %d %d %d\n", NR, m, p, v[NR], long + 0
    }'
}

printf '%-70s %9s %6s %4s %4s %7s\n' file sentences median p90 max ">40"
all=$(mktemp)
trap 'rm -f "$all"' EXIT
for f in "${groups[@]}"; do
  sentence_words "$f" | tee -a "$all" | summary | {
    read -r n m p x l
    printf '%-70s %9s %6s %4s %4s %7s\n' "$f" "$n" "$m" "$p" "$x" "$l"
  }
done
summary <"$all" | {
  read -r n m p x l
  printf '%-70s %9s %6s %4s %4s %7s\n' "all" "$n" "$m" "$p" "$x" "$l"
}
