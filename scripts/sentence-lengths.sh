#!/usr/bin/env bash
# Measures how long the sentences of the committed reports and the README are (issue "The report
# as a document": answers a reader can scan). Prose only: code blocks, table rows, headings and
# HTML comments are left out; a list item counts as prose. A sentence ends at '.', '!', '?' or ':'
# followed by a space or the end of a line, or at the end of a paragraph or list item; a word is a
# run of non-space characters. Prints one line per file group: sentences, median, p90 and max
# words, how many sentences have more than 40 words, and how many paragraphs (not list items)
# hold 5 sentences or more (a legend a reader has to parse rather than scan).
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

# The word count of every sentence of the files given, one per line; with `paragraphs` as the
# first argument, the sentence count of every paragraph that is not a list item instead.
sentence_words() {
  local mode=words
  if [ "$1" = paragraphs ]; then mode=paragraphs; shift; fi
  awk -v mode="$mode" '
    function flush(   n, i, words, s, parts, sentences) {
      if (para == "") return
      gsub(/[.!?:]([ \t]+|$)/, "&\n", para)
      n = split(para, parts, "\n")
      sentences = 0
      for (i = 1; i <= n; i++) {
        s = parts[i]
        words = split(s, w, /[ \t]+/)
        if (s ~ /^[ \t]*$/) continue
        if (words > 1 && w[words] == "") words--
        if (w[1] == "") words--
        if (words > 0) { sentences++; if (mode == "words") print words }
      }
      if (mode == "paragraphs" && !item && sentences > 0) print sentences
      para = ""; item = 0
    }
    /^```/ { flush(); code = !code; next }
    code { next }
    /^<!--/ || /^#/ || /^\|/ { flush(); next }
    /^[ \t]*$/ { flush(); next }
    /^[ \t]*([-*]|[0-9]+\.) / { flush(); sub(/^[ \t]*([-*]|[0-9]+\.) /, ""); para = $0; item = 1; next }
    { para = (para == "" ? $0 : para " " $0) }
    END { flush() }' "$@"
}

# How many of the paragraph sentence counts on standard input are 5 or more.
long_paragraphs() { awk '$1 >= 5 { n++ } END { print n + 0 }'; }

# "sentences median p90 max over40" of the counts on standard input.
summary() {
  sort -n | awk '{ v[NR] = $1; if ($1 > 40) long++ }
    END {
      if (NR == 0) { print "0 - - - 0"; exit }
      m = v[int((NR + 1) / 2)]; p = v[int(0.9 * (NR - 1)) + 1]
      printf "%d %d %d %d %d\n", NR, m, p, v[NR], long + 0
    }'
}

printf '%-70s %9s %6s %4s %4s %7s %9s\n' file sentences median p90 max ">40" "paras>=5"
all=$(mktemp)
trap 'rm -f "$all"' EXIT
long_all=0
for f in "${groups[@]}"; do
  long=$(sentence_words paragraphs "$f" | long_paragraphs)
  long_all=$((long_all + long))
  sentence_words "$f" | tee -a "$all" | summary | {
    read -r n m p x l
    printf '%-70s %9s %6s %4s %4s %7s %9s\n' "$f" "$n" "$m" "$p" "$x" "$l" "$long"
  }
done
summary <"$all" | {
  read -r n m p x l
  printf '%-70s %9s %6s %4s %4s %7s %9s\n' "all" "$n" "$m" "$p" "$x" "$l" "$long_all"
}
