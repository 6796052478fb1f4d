# Sourced by reports' CLI tests that validate junit.xml: their arguments, fail, xmllint (a missing
# one fails the test: scripts/install-deps.sh installs libxml2-utils), and a private working
# folder, removed on exit, that the test runs in.
# usage (from the test): source "$(dirname "${BASH_SOURCE[0]}")/cli_test_setup.sh" "$@"
truelight=$1
source_dir=$2
schema=$source_dir/reports/junit/junit.xsd
fail() { echo "FAIL: $*"; exit 1; }
command -v xmllint >/dev/null ||
  fail "xmllint is missing: install Debian's libxml2-utils (scripts/install-deps.sh)"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work" || fail "cannot enter $work"
