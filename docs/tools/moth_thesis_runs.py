#!/usr/bin/python3
"""The thesis's Moth runs beside ours: Markdown tables and PNG plots (thesis appendix B).

Usage:
  docs/tools/moth_thesis_runs.py takeoff RUN.csv [--reference DIR] [--png FILE]
  docs/tools/moth_thesis_runs.py heel_pid RUN.csv [--reference DIR] [--png FILE]

`takeoff` compares a record of scenarios/moth_takeoff.yaml with table B.3, `heel_pid`
one of scenarios/moth_heel_pid.yaml with tables B.1 and B.2. The tables (our value,
the thesis's, the difference, at the table's times) go to standard output, the plot
to --png. DIR defaults to ../shared/reference from the repository root.

Sign conventions: ours are docs/conventions.md (heel starboard side down positive;
the crew to windward on starboard tack at positive y). The thesis's crew sits to
windward at negative y and its heel has the crew's sign (B.1: crew -1.25 m, heel
-1.426 deg with the boat trimmed to windward), so its crew_y and heel are shown with
the sign flipped ("thesis, our signs"). Its "sink" is the height change of its own
reference point; ours is the body origin's NED depth, so the tables compare the rise
from t = 0. The apparent wind is exact kinematics at the body origin, horizontal
(as the thesis's tables: TWS 8 kn, TWA 70 deg, BSP 8.407 kn give AWS 13.442 kn,
AWA 34.004 deg).

Needs python3-matplotlib (Debian) for --png only.
"""
import argparse
import csv
import math
import os
import sys

KNOT = 1852.0 / 3600.0


def read(path):
    rows = list(csv.DictReader(open(path)))
    return {k: [float(r[k]) for r in rows] for k in rows[0].keys()}


def at(run, t):
    """Index of the sample at time t (the record is on a regular grid)."""
    times = run["time_s"]
    k = min(range(len(times)), key=lambda i: abs(times[i] - t))
    if abs(times[k] - t) > 1e-6:
        sys.exit(f"no sample at t = {t} s in the record")
    return k


def apparent_wind(u, v, yaw_deg, tws_kn, twd_deg):
    """AWS (kn) and AWA (deg, positive over starboard) at the body origin, horizontal."""
    psi = math.radians(yaw_deg)
    vn, ve = u * math.cos(psi) - v * math.sin(psi), u * math.sin(psi) + v * math.cos(psi)
    tws = tws_kn * KNOT
    # Wind from twd moves the air towards twd + 180 deg (NED).
    an = -tws * math.cos(math.radians(twd_deg)) - vn
    ae = -tws * math.sin(math.radians(twd_deg)) - ve
    aws = math.hypot(an, ae)
    awa = math.degrees(math.atan2(-ae, -an)) - yaw_deg
    return aws / KNOT, (awa + 180.0) % 360.0 - 180.0


def takeoff_tws(t):
    # scenarios/moth_takeoff.yaml: 6.7 kn rising linearly to 10 kn over 6 s.
    return 6.7 + (10.0 - 6.7) * min(max(t / 6.0, 0.0), 1.0)


def takeoff(args):
    run = read(args.run)
    b3 = read(os.path.join(args.reference, "thesis_tableB3_moth_transition.csv"))
    down0, sink0 = run["down_m"][0], b3["sink_m"][0]
    print("Motion (ours, thesis, ours - thesis):\n")
    print("| t (s) | TWS (kn) | AWA (deg) | BSP (kn) | rise (m) | pitch (deg) | heel (deg) |")
    print("|---|---|---|---|---|---|---|")
    for j, t in enumerate(b3["time_s"]):
        k = at(run, t)
        tws = takeoff_tws(t)
        _, awa = apparent_wind(run["u_m_s"][k], run["v_m_s"][k], run["yaw_deg"][k], tws, 90.0)
        rise, rise_b3 = down0 - run["down_m"][k], sink0 - b3["sink_m"][j]
        bsp = run["bsp_kn"][k]
        print(f"| {t:.0f} | {tws:.2f} | {awa:.1f}, {b3['awa_deg'][j]:.1f} | {bsp:.2f}, {b3['bsp_kn'][j]:.2f}, "
              f"{bsp - b3['bsp_kn'][j]:+.2f} | {rise:.3f}, {rise_b3:.3f}, {rise - rise_b3:+.3f} | "
              f"{run['pitch_deg'][k]:.2f}, {b3['pitch_deg'][j]:.2f} | {run['heel_deg'][k]:.2f} |")
    print("\nTrims and heading (ours, thesis; the thesis's crew_y with our sign):\n")
    print("| t (s) | crew_y (m) | flat | rudder (deg) | heading (deg) | crew_x (m) |")
    print("|---|---|---|---|---|---|")
    for j, t in enumerate(b3["time_s"]):
        k = at(run, t)
        print(f"| {t:.0f} | {run['controls/crew_y_m'][k]:.3f}, {-b3['crew_y_m'][j]:.3f} | "
              f"{run['controls/flat'][k]:.3f}, {b3['flat'][j]:.3f} | {run['controls/rudder_deg'][k]:.2f}, "
              f"{b3['rudder_deg'][j]:.2f} | {run['yaw_deg'][k]:.2f}, {b3['yaw_deg'][j]:.2f} | "
              f"{run['controls/crew_x_m'][k]:.2f} |")
    hull = run["force/hull/fz_N"]
    k = next((i for i, f in enumerate(hull) if f == 0.0), None)
    if k is not None:
        print(f"\nHull clear of the water from t = {run['time_s'][k]:.2f} s at {run['bsp_kn'][k]:.2f} kn.")
    if args.png:
        plot_takeoff(run, b3, down0, sink0, args.png)


def plot_takeoff(run, b3, down0, sink0, png):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    t = run["time_s"]
    fig, ax = plt.subplots(4, 1, figsize=(8, 10), sharex=True)
    ax[0].plot(t, run["bsp_kn"], label="PASim")
    ax[0].plot(b3["time_s"], b3["bsp_kn"], "o", ms=4, label="thesis, table B.3")
    ax[0].set_ylabel("BSP (kn)")
    ax[1].plot(t, [down0 - d for d in run["down_m"]], label="PASim: body origin")
    ax[1].plot(b3["time_s"], [sink0 - s for s in b3["sink_m"]], "o", ms=4, label="thesis: -(sink - sink(0))")
    ax[1].set_ylabel("rise since t = 0 (m)")
    ax[2].plot(t, run["pitch_deg"], label="pitch, PASim")
    ax[2].plot(b3["time_s"], b3["pitch_deg"], "o", ms=4, label="pitch, thesis")
    ax[2].plot(t, run["heel_deg"], label="heel, PASim")
    ax[2].set_ylabel("angle (deg)")
    ax[3].plot(t, run["controls/crew_y_m"], label="crew_y (m), PASim")
    ax[3].plot(b3["time_s"], [-c for c in b3["crew_y_m"]], "o", ms=4, label="crew_y (m), thesis (our sign)")
    ax[3].plot(t, run["controls/flat"], label="flat, PASim")
    ax[3].plot(b3["time_s"], b3["flat"], "s", ms=4, label="flat, thesis")
    ax[3].set_ylabel("trim")
    ax[3].set_xlabel("time (s)")
    for a in ax:
        a.grid(True, alpha=0.3)
        a.legend(fontsize=8, loc="best")
    fig.suptitle("Moth take-off: TWS 6.7 -> 10 kn over 6 s, TWA 90 deg (thesis 3.7.3, table B.3)")
    fig.tight_layout()
    fig.savefig(png, dpi=90)


def net_roll_moment(run, k):
    """Sum of the elements' roll moments about the body origin (N m)."""
    return sum(v[k] for name, v in run.items() if name.startswith("force/") and name.endswith("/mx_Nm"))


def heel_pid(args):
    run = read(args.run)
    b1 = read(os.path.join(args.reference, "thesis_tableB1_moth_heel_pid.csv"))
    b2 = read(os.path.join(args.reference, "thesis_tableB2_moth_heel_pid_detail.csv"))
    target = -b1["heel_deg"][0]
    print("Table B.1 (ours, thesis with our signs, ours - thesis):\n")
    print("| t (s) | BSP (kn) | heel (deg) | flat | crew_y (m) | AWS (kn) | AWA (deg) | Mx (N m) |")
    print("|---|---|---|---|---|---|---|---|")
    for j, t in enumerate(b1["time_s"]):
        k = at(run, t)
        aws, awa = apparent_wind(run["u_m_s"][k], run["v_m_s"][k], run["yaw_deg"][k], 8.0, 70.0)
        bsp, heel, flat = run["bsp_kn"][k], run["heel_deg"][k], run["controls/flat"][k]
        heel_b1 = -b1["heel_deg"][j]
        print(f"| {t:.0f} | {bsp:.3f}, {b1['bsp_kn'][j]:.3f}, {bsp - b1['bsp_kn'][j]:+.3f} | "
              f"{heel:.4f}, {heel_b1:.3f}, {heel - heel_b1:+.4f} | "
              f"{flat:.4f}, {b1['flat'][j]:.3f}, {flat - b1['flat'][j]:+.3f} | "
              f"{run['controls/crew_y_m'][k]:.3f}, {-b1['crew_y_m'][j]:.3f} | {aws:.3f}, {b1['aws_kn'][j]:.3f} | "
              f"{awa:.3f}, {b1['awa_deg'][j]:.3f} | {net_roll_moment(run, k):.2f}, {b1['mx_Nm'][j]:.2f} |")
    late = [i for i, t in enumerate(run["time_s"]) if t >= b2["time_s"][0] - 1e-9]
    ours = max(abs(run["heel_deg"][i] - target) for i in late)
    theirs = max(abs(-h - target) for h in b2["heel_deg"])
    print(f"\nLast 4 s (table B.2, {b2['time_s'][0]:.1f}-{b2['time_s'][-1]:.1f} s): largest |heel - target| "
          f"{ours:.1e} deg here, {theirs:.3f} deg in the thesis.")
    if args.png:
        plot_heel_pid(run, b1, b2, target, args.png)


def plot_heel_pid(run, b1, b2, target, png):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    t = run["time_s"]
    fig, ax = plt.subplots(3, 1, figsize=(8, 8), sharex=True)
    ax[0].plot(t, run["heel_deg"], label="PASim")
    ax[0].plot(b2["time_s"], [-h for h in b2["heel_deg"]], ".", ms=4, label="thesis, table B.2 (our sign)")
    ax[0].plot(b1["time_s"], [-h for h in b1["heel_deg"]], "o", ms=4, label="thesis, table B.1 (our sign)")
    ax[0].axhline(target, color="grey", lw=0.8, ls="--", label="target 1.426 deg")
    ax[0].set_ylabel("heel (deg)")
    ax[1].plot(t, run["controls/flat"], label="flat, PASim")
    ax[1].plot(b2["time_s"], b2["flat"], ".", ms=4, label="flat, thesis B.2")
    ax[1].plot(b1["time_s"], b1["flat"], "o", ms=4, label="flat, thesis B.1")
    ax[1].set_ylabel("flat")
    ax[2].plot(t, run["bsp_kn"], label="PASim")
    ax[2].plot(b1["time_s"], b1["bsp_kn"], "o", ms=4, label="thesis, table B.1")
    ax[2].set_ylabel("BSP (kn)")
    ax[2].set_xlabel("time (s)")
    for a in ax:
        a.grid(True, alpha=0.3)
        a.legend(fontsize=8, loc="best")
    fig.suptitle("Moth heel PID: TWS 8 kn, TWA 70 deg, heading locked (thesis 3.5.6, tables B.1, B.2)")
    fig.tight_layout()
    fig.savefig(png, dpi=90)


def main():
    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("which", choices=["takeoff", "heel_pid"])
    p.add_argument("run", help="the run's CSV record")
    p.add_argument("--reference", default=os.path.join(root, "..", "shared", "reference"))
    p.add_argument("--png", help="write the plot to this PNG file")
    args = p.parse_args()
    {"takeoff": takeoff, "heel_pid": heel_pid}[args.which](args)


if __name__ == "__main__":
    main()
