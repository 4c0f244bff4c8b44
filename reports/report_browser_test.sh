#!/bin/sh
# SPDX-License-Identifier: MIT
# Opens a report's index.html in headless Chromium (Debian package chromium) and checks that
# every image loads and that no error reaches the console.
#   usage: report_browser_test.sh REPORT_DIR
# A copy of the page with a small script first records window errors, failed resource loads and
# console.error calls; on load it checks img.complete && img.naturalWidth > 0 for every image
# and writes the result into the DOM, which --dump-dom prints. Chromium missing or unable to
# start is the capability "browser" missing (tests/capability.sh): skipped (exit 77), or failed
# under GS_REQUIRE_ALL=1.
set -u
. "$(dirname "$0")/../tests/capability.sh"
dir=${1:?usage: report_browser_test.sh REPORT_DIR}
chromium=${CHROMIUM:-/usr/bin/chromium}
gs_require browser "$chromium not found (Debian package chromium)" test -x "$chromium"
if [ ! -f "$dir/index.html" ]; then echo "FAIL: $dir/index.html does not exist"; exit 1; fi
abs=$(cd "$dir" && pwd)
work=$(mktemp -d)
page="$abs/.browser_test.html"
trap 'rm -rf "$work" "$page"' EXIT INT TERM
run_chromium() {
  timeout 90 "$chromium" --headless --no-sandbox --disable-gpu --disable-background-networking \
    --disable-component-update --disable-sync --no-first-run --user-data-dir="$work/profile" \
    --enable-logging=stderr --v=0 "$@"
}
if ! run_chromium --dump-dom about:blank >"$work/probe.html" 2>"$work/probe.log"; then
  gs_capability_missing browser "$chromium cannot run: $(tail -n 5 "$work/probe.log" | tr '\n' ' ')"
fi

# The page's first line is <!DOCTYPE html>; the checking script goes right after it (a script
# before <html> is parsed into the head), so it sees every later error.
{
  head -n 1 "$abs/index.html"
  cat <<'SCRIPT'
<script>
window.gsErrors = [];
window.addEventListener('error', function (e) {
  var t = e.target;
  if (t && t !== window && (t.src || t.href)) window.gsErrors.push('failed to load ' + (t.src || t.href));
  else window.gsErrors.push('error: ' + e.message);
}, true);
window.addEventListener('unhandledrejection', function (e) { window.gsErrors.push('unhandled rejection: ' + e.reason); });
(function () {
  var original = console.error;
  console.error = function () {
    window.gsErrors.push('console.error: ' + Array.prototype.join.call(arguments, ' '));
    return original.apply(console, arguments);
  };
})();
window.addEventListener('load', function () {
  var bad = [], imgs = document.images;
  for (var i = 0; i < imgs.length; i++)
    if (!(imgs[i].complete && imgs[i].naturalWidth > 0)) bad.push(imgs[i].getAttribute('src'));
  var r = document.createElement('pre');
  r.id = 'gs-result';
  r.textContent = 'GS' + 'RESULT images=' + imgs.length + ' bad=' + bad.length + ' errors=' + window.gsErrors.length +
    ' details=' + JSON.stringify(bad.concat(window.gsErrors));
  document.body.appendChild(r);
});
</script>
SCRIPT
  tail -n +2 "$abs/index.html"
} >"$page"

run_chromium --virtual-time-budget=15000 --dump-dom "file://$page" >"$work/dom.html" 2>"$work/chromium.log"
rc=$?
result=$(grep -o 'GSRESULT[^<]*' "$work/dom.html" | head -n 1)
if [ $rc -ne 0 ] || [ -z "$result" ]; then
  echo "FAIL: chromium exit $rc, no result in the DOM"; tail -n 20 "$work/chromium.log"; exit 1
fi
echo "$result"
status=0
case "$result" in
  *" bad=0 errors=0 "*) ;;
  *) echo "FAIL: an image did not load or an error was reported"; status=1 ;;
esac
case "$result" in
  *"images=0 "*) echo "FAIL: the page has no images"; status=1 ;;
esac
# Errors Chromium itself logged for the page (uncaught exceptions, console errors).
if grep -E 'CONSOLE\(|Uncaught' "$work/chromium.log" | grep -qiE 'error|uncaught'; then
  echo "FAIL: console errors:"; grep -E 'CONSOLE\(|Uncaught' "$work/chromium.log"; status=1
fi
[ $status -eq 0 ] && echo "ok: every image loaded, no console errors"
exit $status
