# pasim linearise: the test box's modes (hand-checkable: heave omega_n = sqrt(rho g L B / m)
# = 10.03 rad/s, zeta = 1500 / (2 sqrt(k m)) = 0.374), the Moth's roll divergence and an
# LQR gain file for the lqr autopilot, and the errors.
source "$(dirname "$0")/lib.sh"
box="$PASIM_SOURCE_DIR/boats/test_box/test_box.yaml"
moth="$PASIM_SOURCE_DIR/boats/moth/moth.yaml"
out=$("$PASIM" linearise "$box" --tws 0 --twa 0 --balance surge,heave,pitch --trim throttle=60%)
expect_in "equilibrium 'test_box' at TWS 0 kn, TWA 0 deg (displacement): 3.000 m/s" "$out"
echo "$out" | grep -E '^  -3\.7500 \+ 9\.3029i \(pair\) +10\.0303 +0\.374 .*w 1\.00, down 1\.00' >/dev/null || fail "box heave mode: $out"
echo "$out" | grep -q "UNSTABLE" && fail "the box has no unstable mode: $out"
# The Moth foiling at 12 kn, TWA 90, roll balanced by the crew: the roll divergence, and gains.
out=$("$PASIM" linearise "$moth" --tws 12 --twa 90 --roll-by crew_y --trim flat=0.55 --trim crew_x=-0.35m \
  --foiling-height 0.9 --states down,heel,pitch,heading,u,v,w,p,q,r --inputs crew_y,flat,rudder \
  --q heel=5deg,heading=10deg,p=10deg/s --r crew_y=0.2m,flat=0.1,rudder=3deg --dt 0.05 -o "$work/moth_lqr.yaml")
expect_in "(foiling)" "$out"
echo "$out" | grep -E '^  \+0\.[0-9]+ .*heel 1\.00.*UNSTABLE' >/dev/null || fail "no roll divergence: $out"
expect_in "LQR at dt 0.05 s" "$out"
[ "$(echo "$out" | sed -n '/^LQR at/,$p' | grep -c UNSTABLE)" -eq 0 ] || fail "closed loop unstable: $out"
for key in "boat: moth" "dt: 0.05 s" "  - {name: heel, x0: 0, unit: rad}" "  - {name: crew_y, u0: " "k:"; do
  grep -qF "$key" "$work/moth_lqr.yaml" || fail "gain file lacks [$key]"
done
[ "$(sed -n '/^k:/,/^#/p' "$work/moth_lqr.yaml" | grep -c '^  - \[')" -eq 3 ] || fail "K should have 3 rows"
# Designed on the inputs' rates: K has a column per state and per input.
out=$("$PASIM" linearise "$moth" --tws 12 --twa 90 --roll-by crew_y --trim flat=0.55 --trim crew_x=-0.35m \
  --foiling-height 0.9 --states down,heel,pitch,heading,u,v,w,p,q,r --inputs crew_y,flat,rudder --input-rates \
  --q heel=2deg,heading=5deg,crew_y=0.3m,flat=0.2,rudder=3deg --r crew_y=0.2m/s,flat=0.15/s,rudder=20deg/s \
  --dt 0.05 -o "$work/moth_lqr_rates.yaml")
[ "$(echo "$out" | sed -n '/^LQR at/,$p' | grep -c UNSTABLE)" -eq 0 ] || fail "rate design: closed loop unstable: $out"
grep -qx "input_rates: true" "$work/moth_lqr_rates.yaml" || fail "no input_rates in the gain file"
sed -n '/^k:/,/^#/p' "$work/moth_lqr_rates.yaml" | grep '^  - \[' | awk -F, '{ if (NF != 13) exit 1 }' || fail "K should have 13 columns"
# The gain file drives the lqr autopilot: the scenario checks (the plugin reads and binds it).
cat > "$work/lqr_scenario.yaml" <<YAML
boat: $moth
environment: [{model: constant_wind, parameters: {tws: 12 kn, twd: 90 deg}}]
controllers: [{autopilot: lqr, parameters: {gains: moth_lqr.yaml}}]
time: {duration: 1 s, step: 0.005 s}
YAML
out=$("$PASIM" check "$work/lqr_scenario.yaml")
expect_in "1 controllers" "$out"
set +e
err=$("$PASIM" linearise "$box" --tws 0 --twa 0 --balance surge,heave,pitch --trim throttle=60% --states heading,u,r \
  --inputs throttle --q heading=5deg --r throttle=0.1 -o "$work/x.yaml" 2>&1)
code=$?
expect_in "not stabilisable: the neutral mode z = 1+0i" "$err"
[ "$code" -eq 1 ] || fail "an unstabilisable pair should exit 1, got $code"
err=$("$PASIM" linearise "$box" --tws 0 --twa 0 --balance surge,heave,pitch --trim throttle=60% --states u,r \
  --inputs throttle --q yaw=5deg --r throttle=0.1 -o "$work/x.yaml" 2>&1)
expect_in "--q yaw=5deg: 'yaw' is not one of the --states (u, r)" "$err"
err=$("$PASIM" linearise "$box" --tws 0 --twa 0 --balance surge,heave,pitch --trim throttle=60% --states u,r \
  --inputs throttle --q throttle=0.1 --r throttle=0.1 -o "$work/x.yaml" 2>&1)
expect_in "the inputs are states only with --input-rates" "$err"
err=$("$PASIM" linearise "$box" --tws 0 --twa 0 --balance surge,heave,pitch --states u,roll_rate 2>&1)
expect_in "unknown state 'roll_rate': one of north, east, down" "$err"
err=$("$PASIM" linearise "$box" --tws 0 --twa 0 --balance surge,heave,pitch --inputs rudder 2>&1)
expect_in "has no adjustment 'rudder' (it has: throttle)" "$err"
set -e
echo "ok"
