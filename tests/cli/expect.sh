#!/usr/bin/env bash
# usage: expect.sh CODE REGEX COMMAND...
# Runs COMMAND, and passes when it exits with CODE and its combined output
# matches the extended regular expression REGEX.
code=$1; regex=$2; shift 2
out=$("$@" 2>&1); got=$?
printf '%s\n' "$out"
if [ "$got" -ne "$code" ]; then echo "expect.sh: exit code $got, expected $code"; exit 1; fi
if ! grep -Eq -- "$regex" <<< "$out"; then echo "expect.sh: output does not match /$regex/"; exit 1; fi
