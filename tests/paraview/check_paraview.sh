#!/bin/sh
# ParaView.OpensRunXmf: a short dam break, then run.xmf opened and checked
# (open_run_xmf.py) and the paper's figures drawn (paraview_figures.py), both
# under one virtual display (two xvfb-run calls in a row can race for it).
# Usage: check_paraview.sh EMPS_CLI SOURCE_DIR OUT_DIR PVPYTHON XVFB_RUN
set -eu
cli=$1 src=$2 out=$3 pvpython=$4 xvfb=$5
rm -rf "$out"
"$cli" run "$src/cases/dam_break.toml" --quiet --end-time 0.05 --out "$out"
"$xvfb" -a -s "-screen 0 1024x768x24" sh -c \
    "'$pvpython' '$src/tests/paraview/open_run_xmf.py' '$out' && '$pvpython' '$src/scripts/paraview_figures.py' '$out'"
test -s "$out/paraview.png"
test -s "$out/paraview_fig1_speed.png"
