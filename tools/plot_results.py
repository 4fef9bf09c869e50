#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Publication figures from an edem example's output folder.

    python3 tools/plot_results.py OUTDIR [--format png,pdf] [--dpi 200]

Reads whatever of these OUTDIR holds and writes one figure per kind into OUTDIR, as
<name>.png (and .pdf):

- curve.csv + summary.json of examples/shear_wall: `load_angle`, the load against the actual
  and the apparent shear deformation angle, with the characteristic-value construction of
  docs/method.md section 7 (lines I, II, III, Py, the equal-area bilinear, du, P1/150);
- failures.csv (+ the wall's size from summary.json): `failure_map`, the nails coloured and
  numbered by the order they failed in;
- curve.csv of examples/cyclic_wall (with envelope.csv, cycles.csv): `hysteresis` and
  `cycle_energy`;
- drift.csv of examples/wall_earthquake: `drift`;
- spectrum.csv of examples/response_spectrum: `spectrum`;
- ida.csv + fragility.json of examples/wall_ida: `ida`.

Needs matplotlib and pandas (Debian: python3-matplotlib python3-pandas; note that a python3
from elsewhere on PATH may not see Debian's packages: run /usr/bin/python3 then). Exit codes:
0 figures written, 1 nothing recognised in OUTDIR, 2 bad arguments or unreadable files.
The columns and units are those of README.md, "Reading the results".
"""

import argparse
import json
import math
import os
import sys

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import pandas as pd
except ImportError as e:  # pragma: no cover - environment problem
    sys.exit(f"plot_results: {e}: install matplotlib and pandas (Debian: "
             "apt-get install python3-matplotlib python3-pandas)")


def read_json(path):
    with open(path, encoding="utf-8") as f:
        return json.load(f)


def save(fig, out, name, formats, dpi):
    paths = []
    for fmt in formats:
        p = os.path.join(out, f"{name}.{fmt}")
        fig.savefig(p, dpi=dpi, bbox_inches="tight")
        paths.append(p)
    plt.close(fig)
    return paths


def style(ax, xlabel, ylabel, title):
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.grid(True, color="#dddddd", linewidth=0.6)


def load_angle(out, curve, summary, formats, dpi):
    """Load against both shear angles, the construction on the actual one."""
    fig, ax = plt.subplots(figsize=(7.0, 4.6))
    has_actual = "actual_angle_rad" in curve
    if has_actual:
        ax.plot(curve["actual_angle_rad"], curve["load_kN"], color="#0072b2",
                label="actual angle (rocking removed)")
        ax.plot(curve["angle_rad"], curve["load_kN"], color="#999999", linestyle="--",
                linewidth=1.0, label="apparent angle")
    else:
        ax.plot(curve["angle_rad"], curve["load_kN"], color="#0072b2", label="simulation")
    c = summary or {}
    H = c.get("parameters", {}).get("height_m")
    if "Pmax_kN" in c and H:
        con = c.get("construction", {})
        g = lambda mm: mm * 1e-3 / H  # noqa: E731 - displacement [mm] to angle [rad]
        if con:
            # line I through the 0.1 and 0.4 Pmax points, II through 0.4 and 0.9, III parallel
            # to II through the tangent point; Py where I and III meet
            x_end = g(con["d_I_III_mm"]) * 1.6
            ax.plot([0, x_end], [con["P_01_kN"] - con["slope_I_kN_per_mm"] * con["d_01_mm"],
                                 con["P_01_kN"] + con["slope_I_kN_per_mm"] * (x_end * H * 1e3 - con["d_01_mm"])],
                    color="#009e73", linewidth=0.9, label="line I (0.1-0.4 Pmax)")
            x2 = [g(con["d_04_mm"]) * 0.5, g(con["d_09_mm"]) * 1.1]
            ax.plot(x2, [con["P_04_kN"] + con["slope_II_kN_per_mm"] * (x * H * 1e3 - con["d_04_mm"]) for x in x2],
                    color="#e69f00", linewidth=0.9, label="line II (0.4-0.9 Pmax)")
            x3 = [0.0, g(con["d_09_mm"]) * 1.1]
            ax.plot(x3, [con["intercept_III_kN"] + con["slope_II_kN_per_mm"] * x * H * 1e3 for x in x3],
                    color="#e69f00", linewidth=0.9, linestyle=":", label="line III (tangent)")
        ax.plot([0, c["dv_mm"] * 1e-3 / H, c["du_mm"] * 1e-3 / H], [0, c["Pu_kN"], c["Pu_kN"]],
                color="#cc79a7", linestyle="--", label=f"equal-area bilinear, Pu {c['Pu_kN']:.2f} kN")
        ax.plot([c["gamma_Pmax_rad"]], [c["Pmax_kN"]], "o", color="#d55e00")
        ax.annotate(f"Pmax {c['Pmax_kN']:.2f} kN", (c["gamma_Pmax_rad"], c["Pmax_kN"]),
                    textcoords="offset points", xytext=(6, 4), fontsize=8)
        ax.plot([c["gamma_y_rad"]], [c["Py_kN"]], "o", color="#009e73")
        ax.annotate(f"Py {c['Py_kN']:.2f} kN", (c["gamma_y_rad"], c["Py_kN"]),
                    textcoords="offset points", xytext=(6, -12), fontsize=8)
        ax.axvline(c["gamma_u_rad"], color="#666666", linewidth=0.8, linestyle="--")
        ax.annotate("du", (c["gamma_u_rad"], 0), textcoords="offset points", xytext=(3, 3), fontsize=8)
        if c.get("P1_150_kN") is not None:
            ax.plot([1 / 150], [c["P1_150_kN"]], "s", color="#56b4e9", markersize=4,
                    label=f"P1/150 {c['P1_150_kN']:.2f} kN")
    ax.set_xlim(left=0)
    ax.set_ylim(bottom=0)
    style(ax, "shear deformation angle [rad]", "load [kN]",
          "Load vs shear deformation angle" + (" (values on the actual angle)" if has_actual else ""))
    ax.legend(fontsize=7, loc="lower right")
    return save(fig, out, "load_angle", formats, dpi)


def failure_map(out, failures, summary, formats, dpi):
    par = (summary or {}).get("parameters", {})
    W, H = par.get("width_m", failures["x_m"].max()), par.get("height_m", failures["y_m"].max())
    fig, ax = plt.subplots(figsize=(3.2, 7.0))
    ax.plot([0, W, W, 0, 0], [0, 0, H, H, 0], color="#8b5a2b", linewidth=4, zorder=1)
    n = len(failures)
    cmap = plt.get_cmap("viridis")
    for _, f in failures.iterrows():
        colour = cmap((f["order"] - 1) / max(n - 1, 1))
        marker = "o" if f["kind"] == "nail" else "s"
        ax.scatter([f["x_m"]], [f["y_m"]], color=colour, marker=marker, s=40, zorder=3,
                   edgecolors="black", linewidths=0.5)
        on_side = 1e-9 < f["y_m"] < H - 1e-9
        dx = (-0.05 if f["x_m"] < W / 2 else 0.05) if on_side else 0.0
        dy = 0.0 if on_side else (-0.07 if f["y_m"] < H / 2 else 0.04)
        ax.annotate(str(int(f["order"])), (f["x_m"] + dx, f["y_m"] + dy), fontsize=6,
                    ha="center", va="center")
    ax.set_aspect("equal")
    ax.set_xlim(-0.15, W + 0.15)
    ax.set_ylim(-0.15, H + 0.1)
    ax.set_xticks([])
    ax.set_yticks([])
    ax.set_title(f"Failure order ({n} failures)", fontsize=9)
    return save(fig, out, "failure_map", formats, dpi)


def hysteresis(out, curve, folder, formats, dpi):
    fig, ax = plt.subplots(figsize=(7.0, 4.6))
    ax.plot(curve["angle_rad"], curve["load_kN"], color="#0072b2", linewidth=0.6, label="load")
    env = os.path.join(folder, "envelope.csv")
    written = []
    if os.path.exists(env):
        e = pd.read_csv(env)
        summary = os.path.join(folder, "summary.json")
        H = read_json(summary).get("parameters", {}).get("height_m", 2.5) if os.path.exists(summary) else 2.5
        for side, colour in ((1, "#d55e00"), (-1, "#009e73")):
            s = e[e["side"] == side]
            ax.plot(s["displacement_mm"] * 1e-3 / H, s["load_kN"], color=colour, linewidth=2,
                    label=f"first-cycle envelope ({'+' if side > 0 else '-'})")
    style(ax, "apparent shear angle [rad]", "load [kN]", "Hysteresis")
    ax.legend(fontsize=7, loc="lower right")
    written += save(fig, out, "hysteresis", formats, dpi)
    cyc = os.path.join(folder, "cycles.csv")
    if os.path.exists(cyc):
        c = pd.read_csv(cyc)
        fig, ax = plt.subplots(figsize=(7.0, 3.6))
        ax.bar(c["cycle"], c["energy_hysteretic_J"], color="#0072b2", label="hysteretic")
        ax.bar(c["cycle"], c["energy_damping_J"], bottom=c["energy_hysteretic_J"].clip(lower=0),
               color="#999999", label="particle damping")
        style(ax, "cycle", "energy [J]", "Energy per cycle")
        ax.legend(fontsize=7)
        written += save(fig, out, "cycle_energy", formats, dpi)
    return written


def drift(out, d, formats, dpi):
    fig, ax = plt.subplots(figsize=(7.0, 3.6))
    ax.plot(d["time_s"], d["drift_angle_rad"], color="#0072b2", linewidth=0.8, label="drift angle")
    ax2 = ax.twinx()
    ax2.plot(d["time_s"], d["ground_accel_m_per_s2"] / 9.80665, color="#999999", linewidth=0.4,
             label="ground acceleration")
    ax2.set_ylabel("ground acceleration [g]")
    style(ax, "time [s]", "drift angle [rad]", "Drift history")
    return save(fig, out, "drift", formats, dpi)


def spectrum(out, s, formats, dpi):
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(8.0, 3.4))
    a1.plot(s["period_s"], s["PSA_g"], color="#0072b2")
    style(a1, "period [s]", "PSA [g]", "Pseudo-acceleration")
    a2.plot(s["period_s"], s["D_m"] * 1e3, color="#d55e00")
    style(a2, "period [s]", "D [mm]", "Displacement")
    fig.tight_layout()
    return save(fig, out, "spectrum", formats, dpi)


def ida(out, table, fragility, formats, dpi):
    im = [c for c in table.columns if c.startswith("IM") or c in ("Sa_g", "PGA_g", "im")]
    im = im[0] if im else table.columns[2]
    drift_col = next((c for c in table.columns if "peak_drift" in c), None)
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(9.0, 3.8))
    for rec, g in table.groupby("record"):
        g = g.sort_values(im)
        a1.plot(g[drift_col], g[im], marker=".", linewidth=0.8)
    style(a1, drift_col, im, "IDA curves")
    if fragility:
        med, beta = fragility.get("median"), fragility.get("dispersion")
        if med and beta:
            xs = [med * math.exp(beta * z / 10.0) for z in range(-30, 31)]
            a2.plot(xs, [0.5 * (1 + math.erf(math.log(x / med) / (beta * math.sqrt(2)))) for x in xs],
                    color="#0072b2", label=f"lognormal: median {med:.3g}, beta {beta:.3g}")
    col = next((c for c in table.columns if c.startswith("collapsed")), None)
    if col:
        a2.scatter(table[im], table[col].astype(float), s=8, color="#999999", label="runs")
    style(a2, im, "P(collapse)", "Fragility")
    a2.legend(fontsize=7)
    fig.tight_layout()
    return save(fig, out, "ida", formats, dpi)


def main(argv):
    ap = argparse.ArgumentParser(description="Figures from an edem example's output folder.")
    ap.add_argument("outdir")
    ap.add_argument("--format", default="png,pdf", help="comma-separated: png, pdf, svg")
    ap.add_argument("--dpi", type=int, default=200)
    a = ap.parse_args(argv)
    folder = a.outdir
    if not os.path.isdir(folder):
        print(f"plot_results: '{folder}' is not a directory", file=sys.stderr)
        return 2
    formats = [f.strip() for f in a.format.split(",") if f.strip()]
    bad = [f for f in formats if f not in ("png", "pdf", "svg")]
    if not formats or bad:
        print(f"plot_results: --format '{a.format}': expected png, pdf or svg", file=sys.stderr)
        return 2
    path = lambda n: os.path.join(folder, n)  # noqa: E731
    have = lambda n: os.path.exists(path(n))  # noqa: E731
    written = []
    try:
        summary = read_json(path("summary.json")) if have("summary.json") else None
        if have("curve.csv"):
            curve = pd.read_csv(path("curve.csv"))
            if "drive_mm" in curve.columns:  # cyclic_wall
                written += hysteresis(folder, curve, folder, formats, a.dpi)
            else:
                written += load_angle(folder, curve, summary, formats, a.dpi)
        if have("failures.csv"):
            f = pd.read_csv(path("failures.csv"))
            if len(f) > 0 and {"x_m", "y_m", "order"} <= set(f.columns):
                written += failure_map(folder, f, summary, formats, a.dpi)
        if have("drift.csv"):
            written += drift(folder, pd.read_csv(path("drift.csv")), formats, a.dpi)
        if have("spectrum.csv"):
            written += spectrum(folder, pd.read_csv(path("spectrum.csv")), formats, a.dpi)
        if have("ida.csv"):
            frag = read_json(path("fragility.json")) if have("fragility.json") else None
            written += ida(folder, pd.read_csv(path("ida.csv")), frag, formats, a.dpi)
    except (OSError, ValueError, KeyError) as e:
        print(f"plot_results: reading {folder}: {e}", file=sys.stderr)
        return 2
    if not written:
        print(f"plot_results: nothing to plot in {folder} (expected curve.csv, failures.csv, "
              "drift.csv, spectrum.csv or ida.csv)", file=sys.stderr)
        return 1
    for p in written:
        print(p)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
