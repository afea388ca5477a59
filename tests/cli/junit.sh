#!/usr/bin/env bash
# usage: junit.sh COBUILD XSD DATA WORK
# The JUnit files of validate, run and sweep check against the schema the
# CI tools read (tests/data/junit.xsd, with xmllint), and name what failed.
set -euo pipefail
cobuild=$1; xsd=$2; data=$3; work=$4
mkdir -p "$work"
check() { xmllint --noout --schema "$xsd" "$1" 2>&1 | grep -q "validates" || { echo "invalid: $1"; xmllint --noout --schema "$xsd" "$1"; exit 1; }; }
# a blueprint whose 7th block tips it: that part's case fails, the ones below pass
"$cobuild" validate "$data/worlds/leaning_tower.yaml" --junit "$work/validate.xml" > /dev/null && exit 1
check "$work/validate.xml"
grep -q '<testcase name="b05" classname="cobuild.validate.leaning_tower" time="[0-9.]*"/>' "$work/validate.xml"
grep -A1 '<testcase name="b06"' "$work/validate.xml" | grep -q '<failure message="missing dependency: not stable with its Gp ancestors placed'
# a run that builds: every rule passes
"$cobuild" run "$data/../../worlds/examples/tower3.yaml" --junit "$work/run.xml" > /dev/null
check "$work/run.xml"
grep -q '<testsuites name="cobuild" tests="5" failures="0"' "$work/run.xml"
# a run that does not: the unstable rule fails, naming the part
"$cobuild" run "$data/worlds/leaning_tower.yaml" --junit "$work/run_fails.xml" > /dev/null && exit 1
check "$work/run_fails.xml"
grep -A1 '<testcase name="unstable"' "$work/run_fails.xml" | grep -q 'message="unstable b06 at t = '
# a sweep: a case per run
"$cobuild" sweep "$data/../../worlds/examples/tower3.yaml" --seeds 1-3 --no-physics --junit "$work/sweep.xml" > /dev/null
check "$work/sweep.xml"
[ "$(grep -c '<testcase ' "$work/sweep.xml")" -eq 3 ]
# a file that does not load: one failing case with the error
"$cobuild" validate "$data/bad/cycle.yaml" --junit "$work/bad.xml" > /dev/null 2>&1 && exit 1
check "$work/bad.xml"
grep -q 'dependency cycle in Gp: a -&gt; b -&gt; a' "$work/bad.xml"
echo "junit: ok"
