#!/usr/bin/env bash
# Seeds each fuzz target's corpus (fuzz/corpus/<target>, not in git) from
# the shipped files: the profiles of data/profiles and the case files of
# examples/ and data/tables (docs/fuzzing.md).
set -euo pipefail
cd "$(dirname "$0")/.."
mkdir -p fuzz/corpus/{simpack,miniprof_wheel,miniprof_rail,csv,case}
cp -n data/profiles/*.prr data/profiles/*.prw fuzz/corpus/simpack/
cp -n data/profiles/*.whl fuzz/corpus/miniprof_wheel/
cp -n data/profiles/*.BAN fuzz/corpus/miniprof_rail/
cp -n examples/*.csv fuzz/corpus/csv/
cp -n examples/*.toml data/tables/*.toml fuzz/corpus/case/
# the CSV forms docs/profiles.md describes besides the shipped rail crown:
# a labelled wheel in tab-separated metres-as-mm, and decimal commas
printf '# kind = wheel\n# units = mm\n-30\t2.0\n-20\t0.5\n0\t0\n20\t0.4\n30\t1.2\n' >fuzz/corpus/csv/wheel_tabs.csv
printf '# kind = rail\r\n-10;-0,5\r\n-5;-0,125\r\n0;0\r\n5;-0,125\r\n10;-0,5\r\n' >fuzz/corpus/csv/rail_commas.csv
