#!/usr/bin/env bash
# Renders a codelevel HTML report in headless Chromium and checks the page's content (the DOM
# after parsing and layout): the results table, the paper comparison, the claims, the aggregates,
# the regression check, the inline SVG figures. Every figure the HTML names must load: a script
# appended to a copy of the page measures each figure's inline SVG after layout (its size, its
# drawn bounding box and its marks must be non-empty), and its SVG (and PDF, when the report says
# it drew PDFs) in figures/ must be non-empty files. Builds a small synthetic store with sqlite3
# if no report is given.
#   scripts/render-report-test.sh [REPORT.html]     (default: a synthetic report built here)
#   SHOTS=DIR scripts/render-report-test.sh ...     also writes DIR/<figure>.png, a headless
#                                                   Chromium screenshot of each figure's SVG
# Needs: a built codelevel (build-report/ or build/, or $CODELEVEL), sqlite3; installs chromium
# with apt-get if it is missing. Exit 0 when every check passes.
set -euo pipefail
cd "$(dirname "$0")/.."
start=$(date +%s.%N)

if ! command -v chromium >/dev/null 2>&1; then
  echo "render-report-test: installing chromium (apt-get)"
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends chromium >/dev/null
fi

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
html="${1:-}"
if [ -z "$html" ]; then
  bin="${CODELEVEL:-}"
  for b in build-report/apps/codelevel build/apps/codelevel; do
    [ -z "$bin" ] && [ -x "$b" ] && bin="$b"
  done
  [ -n "$bin" ] || { echo "render-report-test: no codelevel binary (set CODELEVEL)"; exit 2; }
  cat >"$work/synth.toml" <<'TOML'
name = "synth"
description = "Synthetic Table 2 check"
reduced = true
paper_table = "table2"
score = "final5"
agents = 4
steps = 20480
envs = ["Walker2d-v2", "Hopper-v2"]
algos = ["ppo", "ppo-m", "trpo", "trpo-plus"]
[tolerance]
relative = 0.15

[report]
claims = ["acli-gt-aai", "trpo-plus-gt-trpo"]
aggregates = ["aai", "acli", "rliable"]

[[report.figure]]
kind = "learning_curves"

[[report.figure]]
kind = "performance_profile"

[[report.figure]]
kind = "trust_region"

[[report.figure]]
kind = "paper_table"
TOML
  {
    cat results/schema.sql
    echo "INSERT INTO meta VALUES ('format', 'codelevel-store-2');"
    echo "BEGIN;"
    for algo in ppo ppo-m trpo trpo-plus; do
      for env in Walker2d-v2 Hopper-v2; do
        case "$algo/$env" in
          ppo/Walker2d-v2) m=3292 ;; ppo/Hopper-v2) m=2513 ;;
          ppo-m/Walker2d-v2) m=2735 ;; ppo-m/Hopper-v2) m=2142 ;;
          trpo/Walker2d-v2) m=2791 ;; trpo/Hopper-v2) m=2043 ;;
          trpo-plus/Walker2d-v2) m=3050 ;; trpo-plus/Hopper-v2) m=2466 ;;
        esac
        step=ppo; case $algo in trpo*) step=trpo ;; esac
        for r in 0 1 2 3; do
          id="$algo-$env-$r"
          echo "INSERT INTO runs (run_id, study, cell, replicate, algo, env, seed, config_hash, config_toml, code_version, numerics_version, status) VALUES ('$id', 'synth', '$algo/$env', $r, '$algo', '$env', $r, 'cfg', 'step = \"$step\"', 'script', 'script+float32', 'finished');"
          for i in 0 1 2 3 4 5 6 7 8 9; do
            echo "INSERT INTO iterations (run_id, iteration, env_steps, mean_return, episodes) VALUES ('$id', $i, $(( (i + 1) * 2048 )), $(( m - 60 + 40 * r + 3 * (i - 7) )), 2);"
            echo "INSERT INTO diagnostics VALUES ('$id', $i, 'train', 0.00$((i + 1)), 0.0$((i + 1)), 1.$((i + 1)));"
          done
        done
      done
    done
    echo "COMMIT;"
  } | sqlite3 "$work/results.db"
  "$bin" report --store "$work/results.db" --study "$work/synth.toml" --out "$work/out" 2>"$work/report.log"
  html="$work/out/report.html"
fi

# A copy of the page with a script at the end of its body that measures every figure after
# layout: "FIGURE <id> <width>x<height> bbox=<w>x<h> marks=<n>", or "FIGURE <id> no-svg".
cp "$html" "$work/page.html"
cat >>"$work/page.html" <<'JS'
<script>
(() => {
  const out = [];
  for (const f of document.querySelectorAll('figure[id^="fig-"]')) {
    const svg = f.querySelector('svg');
    if (!svg) { out.push('FIGURE ' + f.id + ' no-svg'); continue; }
    const r = svg.getBoundingClientRect();
    let b = {width: 0, height: 0};
    try { b = svg.getBBox(); } catch (e) {}
    const marks = svg.querySelectorAll('path, polyline, polygon, circle, rect, line, use').length;
    out.push('FIGURE ' + f.id + ' ' + Math.round(r.width) + 'x' + Math.round(r.height) +
             ' bbox=' + Math.round(b.width) + 'x' + Math.round(b.height) + ' marks=' + marks);
  }
  const pre = document.createElement('pre');
  pre.id = 'figure-check';
  pre.textContent = out.join('\n');
  document.body.appendChild(pre);
})();
</script>
JS
chromium_run() {  # chromium_run ARGS...: headless Chromium with a throwaway profile
  chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
    --disable-background-networking --disable-component-update --disable-sync \
    --user-data-dir="$(mktemp -d -p "$work")" "$@" 2>>"$work/chromium.log"
}
chromium_run --dump-dom "file://$work/page.html" >"$work/dom.html"

fail=0
check() {  # check DESCRIPTION PATTERN: the rendered DOM must contain PATTERN (grep -E)
  if grep -qE -- "$2" "$work/dom.html"; then
    echo "ok:   $1"
  else
    echo "FAIL: $1 (pattern: $2)"
    fail=1
  fi
}
check "page title" "<h1 id=\"title\">codelevel report: "
check "results table" "<table id=\"results\">"
check "a PPO row with mean [lo, hi] and n" "<td>PPO</td><td data-cell=\"ppo/[^\"]+\">[0-9]+ \[[0-9]+, [0-9]+\] \(n=[0-9]+\)</td>"
check "paper value beside a cell" "<td>3292 \[3157, 3426\]</td>"
check "verdict beside a cell" "<td class=\"(overlap|higher|lower)\">(CIs overlap|ours higher|ours lower), [+-][0-9]+"
check "AAI and ACLI rows" "<td>ACLI</td>"
check "agreement summary" "<p id=\"summary\">[0-9]+/[0-9]+ cells consistent with the paper"
check "claims checked" "ACLI &gt; AAI on [A-Za-z0-9-]+: <b>(holds|reversed|not resolved)</b> \\("
check "aggregates across tasks" "<table id=\"aggregates\">"
check "probability of improvement" "<li>P\\(TRPO\\+ &gt; TRPO\\), averaged over tasks: [0-9.]+ \\["
check "regression check against the paper" "<ul id=\"check-paper\" class=\"check\">"
check "score label" "score (final5|max|last100) \("
check "configuration per cell" "<table id=\"cells\">"
if grep -q "rendered by gnuplot" "$work/dom.html"; then
  check "inline SVG figure" "<svg"
  check "performance profile figure" "<figure id=\"fig-performance_profile\">"
  # Every figure the HTML names loads, is laid out and draws something; its files are non-empty.
  figdir="$(dirname "$(realpath "$html")")/figures"
  pdfs=0
  grep -qE "with a PDF beside [1-9]" "$work/dom.html" && pdfs=1
  named=$(grep -oE '<figure id="fig-[^"]+"' "$html" | sed 's/.*id="fig-//; s/"$//')
  checked=0
  for id in $named; do
    line=$(grep -oE "FIGURE fig-$id ([0-9]+x[0-9]+ bbox=[0-9]+x[0-9]+ marks=[0-9]+|no-svg)" \
      "$work/dom.html" || true)
    if [[ "$line" =~ ([0-9]+)x([0-9]+)\ bbox=([0-9]+)x([0-9]+)\ marks=([0-9]+) ]] &&
      [ "${BASH_REMATCH[1]}" -gt 0 ] && [ "${BASH_REMATCH[2]}" -gt 0 ] &&
      [ "${BASH_REMATCH[3]}" -gt 0 ] && [ "${BASH_REMATCH[4]}" -gt 0 ] &&
      [ "${BASH_REMATCH[5]}" -ge 5 ] && [ -s "$figdir/$id.svg" ] &&
      { [ $pdfs -eq 0 ] || [ -s "$figdir/$id.pdf" ]; }; then
      checked=$((checked + 1))
    else
      echo "FAIL: figure $id loads and is non-empty (${line:-not measured}; svg $( [ -s "$figdir/$id.svg" ] && echo ok || echo missing), pdf $( [ -s "$figdir/$id.pdf" ] && echo ok || echo missing))"
      fail=1
    fi
    if [ -n "${SHOTS:-}" ] && [ -s "$figdir/$id.svg" ]; then
      mkdir -p "$SHOTS"
      size=$(grep -m1 -oE 'viewBox="0 0 [0-9]+ [0-9]+"' "$figdir/$id.svg" | awk '{print $3 "," $4}' | tr -d '"')
      chromium_run --screenshot="$(realpath -m "$SHOTS")/$id.png" --window-size="${size:-800,600}" \
        "file://$figdir/$id.svg" >/dev/null
    fi
  done
  total=$(echo "$named" | grep -c . || true)
  echo "$([ "$checked" -eq "$total" ] && [ "$total" -gt 0 ] && echo "ok:  " || echo "FAIL:") every figure loads and is non-empty ($checked of $total, PDFs $([ $pdfs -eq 1 ] && echo checked || echo 'not drawn'))"
  [ "$checked" -eq "$total" ] && [ "$total" -gt 0 ] || fail=1
fi
end=$(date +%s.%N)
printf 'render-report-test: %s in %.1f s (chromium %s)\n' "$([ $fail -eq 0 ] && echo passed || echo FAILED)" \
  "$(echo "$end - $start" | bc)" "$(chromium --version 2>/dev/null | awk '{print $2}')"
exit $fail
