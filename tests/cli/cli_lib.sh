# Shared by the CLI test scripts (sourced, after SMAP and PYTHON are set and the working directory
# is the scratch directory): run a command and check its status, stdout, stderr and JSON.
failures=0
checks=0
fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }

# run EXPECTED_STATUS ARGS...: runs smap, keeps stdout/stderr in out.txt/err.txt.
run() {
    local expected=$1
    shift
    checks=$((checks + 1))
    "$SMAP" "$@" >out.txt 2>err.txt
    local status=$?
    if [ "$status" -ne "$expected" ]; then
        fail "smap $* exited $status, expected $expected; stderr: $(cat err.txt)"
        return 1
    fi
    if [ "$expected" -ne 0 ]; then
        local lines
        lines=$(wc -l <err.txt)
        [ "$lines" -eq 1 ] || fail "smap $* wrote $lines lines on stderr, expected one: $(cat err.txt)"
    fi
    return 0
}

# json_check 'PYTHON EXPRESSION over r' ...: the JSON on out.txt must satisfy each expression
# (one Python process for all of them; each failing expression is reported).
json_check() { json_file_check out.txt "$@"; }

# json_file_check FILE 'PYTHON EXPRESSION over r' ...: the same for the JSON in FILE.
json_file_check() {
    local file=$1
    shift
    checks=$((checks + $#))
    local failed
    failed=$("$PYTHON" - "$file" "$@" <<'EOF'
import json, sys
try:
    r = json.load(open(sys.argv[1]))
except ValueError as e:
    print("%s is not JSON (%s)" % (sys.argv[1], e))
    sys.exit(0)
for expression in sys.argv[2:]:
    try:
        ok = eval(expression, {"r": r})
    except Exception:
        ok = False
    if not ok:
        print(expression)
EOF
)
    if [ -n "$failed" ]; then
        while IFS= read -r line; do fail "JSON check failed: $line"; done <<<"$failed"
        echo "  on: $(head -c 2000 "$file")" >&2
    fi
}

expect_stdout() {
    checks=$((checks + 1))
    grep -Eq "$1" out.txt || fail "stdout lacks /$1/: $(cat out.txt)"
}
expect_stderr() {
    checks=$((checks + 1))
    grep -Eq "$1" err.txt || fail "stderr lacks /$1/: $(cat err.txt)"
}

