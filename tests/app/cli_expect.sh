#!/usr/bin/env bash
# cli_expect.sh RC STDERR_REGEX STDOUT_REGEX -- COMMAND...
# Runs COMMAND and checks its exit code, that stderr matches STDERR_REGEX (and is one line when RC is 2),
# that stdout matches STDOUT_REGEX, and that stdout never contains a NaN or an infinity.
set -u
rc_want=$1; err_re=$2; out_re=$3; shift 4
out=$("$@" 2>/tmp/cli_expect.$$.err); rc=$?
err=$(cat /tmp/cli_expect.$$.err); rm -f /tmp/cli_expect.$$.err
fail() { echo "FAIL: $*"; echo "--- command: $*"; echo "--- rc $rc; stdout:"; echo "$out"; echo "--- stderr:"; echo "$err"; exit 1; }
[ "$rc" = "$rc_want" ] || fail "exit code $rc, expected $rc_want"
if [ "$rc_want" = 2 ]; then
  [ "$(printf '%s\n' "$err" | wc -l)" = 1 ] || fail "stderr is not one line"
fi
[[ "$err" =~ $err_re ]] || fail "stderr does not match /$err_re/"
[[ "$out" =~ $out_re ]] || fail "stdout does not match /$out_re/"
if printf '%s' "$out" | grep -qiE '(^|[^a-z])(nan|inf)([^a-z]|$)'; then fail "NaN or inf in stdout"; fi
exit 0
