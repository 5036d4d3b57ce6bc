# pasim vpp: the polar of the test box (hand-checkable: 3 m/s at 60 % thrust against
# 20 N s/m) and of the Moth, with the CSV and SVG on disk.
source "$(dirname "$0")/lib.sh"
out=$("$PASIM" vpp "$PASIM_SOURCE_DIR/boats/test_box/test_box.yaml" --tws 0 --twa 0 --balance surge,heave,pitch \
  --trim throttle=60% -o "$work/box" -q)
expect_in "vpp 'test_box': 1 points, 1 converged, 0 not" "$out"
[ -f "$work/box/test_box_polar.svg" ] || fail "no SVG written"
head -c 8 "$work/box/test_box_polar.png" | od -An -tx1 | grep -q "89 50 4e 47 0d 0a 1a 0a" || fail "no PNG written"
grep -q "<svg" "$work/box/test_box_polar.svg" || fail "not an SVG"
# bsp 3 m/s = 5.8315 kn
tail -1 "$work/box/test_box_polar.csv" | awk -F, '{ if ($4 < 5.831 || $4 > 5.832 || $12 != 1) exit 1 }' || fail "box speed"
out=$("$PASIM" vpp "$PASIM_SOURCE_DIR/boats/moth/moth.yaml" --tws 6,14 --twa 60,90,130 --trim flat=0.65 \
  --trim crew_x=-0.35m --trim crew_y=1.25m --foiling-height 0.9 -o "$work/moth" -q)
expect_in "vpp 'moth': 6 points, 6 converged, 0 not" "$out"
# Below the take-off wind the Moth sails on its hull; at 14 kn it foils at every angle.
grep -c '^6.000,.*,displacement,' "$work/moth/moth_polar.csv" | grep -qx 3 || fail "6 kn should be displacement"
grep -c '^14.000,.*,foiling,' "$work/moth/moth_polar.csv" | grep -qx 3 || fail "14 kn should foil"
# Roll balanced by the crew, then the flat once the crew is hiked out (12 kn upwind).
out=$("$PASIM" vpp "$PASIM_SOURCE_DIR/boats/moth/moth.yaml" --tws 12 --twa 45 --trim flat=1 --trim crew_x=-0.35m \
  --roll-by crew_y,flat --heel 20 -o "$work/depower" -q)
expect_in "vpp 'moth': 1 points, 1 converged, 0 not" "$out"
head -1 "$work/depower/moth_polar.csv" | grep -q "trim/crew_y,trim/flat," || fail "no crew and flat columns"
tail -1 "$work/depower/moth_polar.csv" | awk -F, '{ if ($11 != 1.45 || $12 >= 1 || $12 <= 0) exit 1 }' || fail "crew hiked out, flat below 1"
set +e
err=$("$PASIM" vpp "$PASIM_SOURCE_DIR/boats/moth/moth.yaml" --roll-by crew_y,flat --optimise flat -q 2>&1)
[ $? -eq 1 ] || fail "a roll adjustment that is also optimised should exit 1"
expect_in "--roll-by flat: it balances roll, so it cannot also be in --optimise" "$err"
err=$("$PASIM" vpp "$PASIM_SOURCE_DIR/boats/moth/moth.yaml" --roll-by crew_y,flat,crew_x -q 2>&1)
expect_in "--roll-by: at most two adjustments" "$err"
err=$("$PASIM" vpp "$PASIM_SOURCE_DIR/boats/moth/moth.yaml" --trim nothing=1 -q 2>&1)
code=$?
set -e
[ "$code" -eq 1 ] || fail "a bad trim should exit 1, got $code"
expect_in "--trim nothing=1: expected NAME=VALUE with NAME an adjustment of moth" "$err"
echo "ok"
