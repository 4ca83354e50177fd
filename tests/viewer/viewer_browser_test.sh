#!/usr/bin/env bash
# The replay page in a real browser (Debian's chromium, headless, software
# WebGL): a match's replay becomes a page much smaller than the replay; it
# loads from a file:// URL with no host resolvable, renders the scene (both arms) at 2 s and at 40 s,
# and the scrubber (driven by the URL's #t=, through its own input event)
# changes what is drawn and the clock the page shows.
#   viewer_browser_test.sh LYNXSTACK CHECK_SCREENSHOTS_PY
set -euo pipefail
lynxstack=$1
check=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$lynxstack" match --seed 1 --replay "$tmp/match.jsonl" >/dev/null
"$lynxstack" replay "$tmp/match.jsonl" --html "$tmp/page.html" >/dev/null
replay_bytes=$(stat -c %s "$tmp/match.jsonl")
page_bytes=$(stat -c %s "$tmp/page.html")
echo "replay $replay_bytes bytes, page $page_bytes bytes"
# three.js is 0.6 MB of it; the match's 1500 frames about 0.8 MB.
if [ "$page_bytes" -gt 3000000 ] || [ "$page_bytes" -gt $((replay_bytes / 4)) ]; then
  echo "viewer_browser_test: the page is $page_bytes bytes" >&2
  exit 1
fi
browser() {
  timeout 120 chromium --headless=new --no-sandbox --disable-gpu-sandbox --use-angle=swiftshader \
    --enable-unsafe-swiftshader --no-first-run --disable-extensions --window-size=1000,700 \
    --hide-scrollbars --user-data-dir="$tmp/profile" --host-resolver-rules="MAP * ~NOTFOUND" \
    "$@" 2>/dev/null
}
browser --screenshot="$tmp/early.png" "file://$tmp/page.html#t=2" >/dev/null
browser --screenshot="$tmp/late.png" "file://$tmp/page.html#t=40" >/dev/null
browser --dump-dom "file://$tmp/page.html#t=40" > "$tmp/dom.html"
grep -q 'data-ready="1"' "$tmp/dom.html" || { echo "viewer_browser_test: the page did not finish loading" >&2; exit 1; }
grep -q 'frame 1000 of 1501; t = 40.00 s' "$tmp/dom.html" || {
  echo "viewer_browser_test: the scrubber did not go to 40 s: $(grep -o 'frame [^<]*' "$tmp/dom.html")" >&2
  exit 1
}
grep -q 'final: red [0-9]*, blue [0-9]*' "$tmp/dom.html" && {
  echo "viewer_browser_test: the final score shows at 40 s" >&2; exit 1; }
/usr/bin/python3 "$check" "$tmp/early.png" "$tmp/late.png"
