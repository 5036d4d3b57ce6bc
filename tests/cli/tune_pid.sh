# pasim tune-pid: a tiny tuning (2 generations of 5) of the test box's speed PI after a
# set-point step, with the Ziegler-Nichols search; the result file; and the errors.
source "$(dirname "$0")/lib.sh"
box="$PASIM_SOURCE_DIR/boats/test_box/test_box.yaml"
cat > "$work/box_speed.yaml" <<YAML
name: box_speed
boat: $box
environment: [{model: constant_wind, parameters: {tws: 0 kn}}]
initial: {velocity: [1 m/s, 0 m/s, 0 m/s], adjustments: {throttle: 0.2}}
dofs: [surge]
controllers:
  - autopilot: pid
    parameters:
      loops:
        - {adjustment: throttle, measure: boat_speed, setpoint: 1 m/s, kp: 1 s/m, ki: 0.1 /m, output_min: 0, output_max: 1}
time: {duration: 15 s, step: 0.05 s}
YAML
out=$("$PASIM" tune-pid "$work/box_speed.yaml" --kp 0.01:3 --ki 0:0.3 --generations 2 --population 5 --seed 4 \
  --set-point-step 1:3 --no-ziegler-nichols -o "$work/tuned.yaml")
expect_in "loop 0: boat_speed by 'throttle'; gains in /kn, /kn/s, s/kn; cost IAE in kn*s" "$out"
expect_in "  generation   2/2     15 runs  best" "$out"
expect_in "DE best (15 runs" "$out"
for key in "autopilot: pid" "measure: boat_speed" "gains: {kp: \"" "criterion: IAE" "set_point_step: {time: 1 s, value: 3 kn}" \
  "  - {generation: 2, runs: 15," "differential_evolution: {generations: 2, population: 5, seed: 4"; do
  grep -qF "$key" "$work/tuned.yaml" || fail "result lacks [$key]: $(cat "$work/tuned.yaml")"
done
# The tuned gains drop into the scenario as they are: the plugin reads their units.
kp=$(sed -n 's/^gains: {kp: "\([^"]*\)", ki: "\([^"]*\)".*/\1/p' "$work/tuned.yaml")
ki=$(sed -n 's/^gains: {kp: "\([^"]*\)", ki: "\([^"]*\)".*/\2/p' "$work/tuned.yaml")
[ -n "$kp" ] && [ -n "$ki" ] || fail "no gains in the result"
sed "s|kp: 1 s/m, ki: 0.1 /m|kp: $kp, ki: $ki|" "$work/box_speed.yaml" > "$work/box_tuned.yaml"
"$PASIM" check "$work/box_tuned.yaml" >/dev/null || fail "the tuned gains do not load"
# The same seed repeats the result.
"$PASIM" tune-pid "$work/box_speed.yaml" --kp 0.01:3 --ki 0:0.3 --generations 2 --population 5 --seed 4 \
  --set-point-step 1:3 --no-ziegler-nichols -q -o "$work/again.yaml" >/dev/null
diff <(grep -v wall_time "$work/tuned.yaml") <(grep -v wall_time "$work/again.yaml") >/dev/null || fail "not reproducible"
# Ziegler-Nichols: the P-only search reports what it found (or why not).
out=$("$PASIM" tune-pid "$work/box_speed.yaml" --kp 0.05:3 --generations 1 --population 5 --set-point-step 1:3 -q \
  -o "$work/zn.yaml")
expect_in "Ziegler-Nichols, P only:" "$out"
grep -q "^ziegler_nichols:" "$work/zn.yaml" || fail "no ziegler_nichols: in the result"
# Errors: exit 1 with the option named.
set +e
err=$("$PASIM" tune-pid "$work/box_speed.yaml" --kp 0.5:0.1 -o "$work/x.yaml" --no-ziegler-nichols 2>&1); rc=$?
[ $rc -eq 1 ] || fail "inverted range: exit $rc"
expect_in "--kp 0.5:0.1: MIN:MAX with MIN <= MAX" "$err"
err=$("$PASIM" tune-pid "$work/box_speed.yaml" --kp 0.1:1 --controller 3 -o "$work/x.yaml" 2>&1); rc=$?
[ $rc -eq 1 ] || fail "bad controller: exit $rc"
expect_in "--controller 3: the scenario has 1 controller(s)" "$err"
err=$("$PASIM" tune-pid "$work/box_speed.yaml" --kp 0.1 -o "$work/x.yaml" 2>&1); rc=$?
[ $rc -eq 1 ] || fail "malformed range: exit $rc"
expect_in "--kp 0.1: expected MIN:MAX" "$err"
err=$("$PASIM" tune-pid "$work/box_speed.yaml" --kp 0:1 -o "$work/x.yaml" 2>&1); rc=$?
[ $rc -eq 1 ] || fail "ZN from kp 0: exit $rc"
expect_in "--zn-kp MIN:MAX with 0 < MIN < MAX" "$err"
set -e
echo "cli.tune_pid: ok"
