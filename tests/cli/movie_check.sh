#!/usr/bin/env bash
# usage: movie_check.sh COBUILD WORLD
# A movie from a short run: ffprobe must read as many frames as cobuild says
# it rendered, at the size asked for.
set -euo pipefail
cobuild=$1; world=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
out=$("$cobuild" run "$world" --movie "$dir/run.mp4" --width 320 --height 240 --frame-every 1)
echo "$out"
frames=$(sed -n 's/^rendered \([0-9]*\) frames.*/\1/p' <<< "$out")
probe=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=width,height,nb_read_frames -of csv=p=0 "$dir/run.mp4")
echo "ffprobe: $probe"
[ "$probe" = "320,240,$frames" ] || { echo "movie_check: expected 320,240,$frames"; exit 1; }
