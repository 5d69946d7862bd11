#!/usr/bin/env python3
"""mpl_figures.py WORK OUT.pdf - the paper report's figures drawn by
matplotlib from the same files (the comparison for bench_reports).

Reads WORK/<scene>/history.csv, WORK/studies/c*/results.csv (+ ellipses.csv,
breakeven.csv) and WORK/validation/validation.csv, as rc_reports does, and
writes one multi-page PDF with the same figures. Prints mpl_draw_s (time
after the imports) so the interpreter start-up can be told apart.
"""
import csv
import glob
import math
import os
import sys
import time

T0 = time.monotonic()
import matplotlib  # noqa: E402

matplotlib.use("pdf")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.backends.backend_pdf import PdfPages  # noqa: E402
from matplotlib.patches import Ellipse  # noqa: E402
import numpy as np  # noqa: E402

T_IMPORT = time.monotonic()


def read_csv(path):
    with open(path, newline="") as fp:
        rows = list(csv.DictReader(fp))
    return [r for r in rows if r.get("status", "ok") == "ok"]


def num(r, k):
    try:
        return float(r[k])
    except (KeyError, ValueError, TypeError):
        return math.nan


def history(work, name):
    p = os.path.join(work, name, "history.csv")
    if not os.path.exists(p):
        return None
    rows = read_csv(p)
    return {k: np.array([num(r, k) for r in rows]) for k in rows[0].keys()} if rows else None


def study(work, prefix, fname="results.csv"):
    for d in sorted(glob.glob(os.path.join(work, "studies", prefix + "*"))):
        p = os.path.join(d, fname)
        if os.path.exists(p):
            return read_csv(p)
    return None


def uniq(rows, k, flt=None):
    return sorted({num(r, k) for r in rows if passes(r, flt) and not math.isnan(num(r, k))})


def passes(r, flt):
    if not flt:
        return True
    return all(k not in r or abs(num(r, k) - v) < 1e-6 * (1 + abs(v)) for k, v in flt.items())


def pick(rows, k, want):
    u = uniq(rows, k)
    return min(u, key=lambda v: abs(v - want)) if u else math.nan


def grid(rows, xk, yk, zk, flt):
    xs, ys = uniq(rows, xk, flt), uniq(rows, yk, flt)
    z = np.full((len(ys), len(xs)), np.nan)
    for r in rows:
        if passes(r, flt):
            try:
                z[ys.index(num(r, yk)), xs.index(num(r, xk))] = num(r, zk)
            except ValueError:
                pass
    return xs, ys, z


def heat(ax, rows, xk, yk, zk, flt, title, cmap="viridis", zl=""):
    xs, ys, z = grid(rows, xk, yk, zk, flt)
    ax.set_title(title)
    if len(xs) > 1 and len(ys) > 1:
        cs = ax.contourf(xs, ys, z, levels=8, cmap=cmap)
        ax.contour(xs, ys, z, levels=cs.levels, colors="k", linewidths=0.5, alpha=0.5)
        plt.colorbar(cs, ax=ax, label=zl)
    ax.set_xlabel(xk)
    ax.set_ylabel(yk)


def path_pages(pdf, runs, equal=False):
    fig = plt.figure(figsize=(8.3, 11.7))
    ax3 = fig.add_subplot(2, 1, 1, projection="3d")
    side, top = fig.add_subplot(2, 2, 3), fig.add_subplot(2, 2, 4)
    styles = ["-", "--", ":", "-."]
    for i, (name, h) in enumerate(runs):
        ax3.plot(h["x_m"], h["y_m"], h["altitude_m"], styles[i % 4], label=name)
        side.plot(h["x_m"], h["altitude_m"], styles[i % 4], label=name)
        top.plot(h["x_m"], h["y_m"], styles[i % 4])
    ax3.set_xlabel("range x (m)")
    ax3.set_ylabel("cross range y (m)")
    ax3.set_zlabel("altitude (m)")
    ax3.legend()
    side.set_xlabel("range x (m)")
    side.set_ylabel("altitude (m)")
    side.grid(True)
    top.set_aspect("equal", adjustable="datalim")
    top.grid(True)
    pdf.savefig(fig)
    plt.close(fig)
    fig, axs = plt.subplots(4, 2, figsize=(8.3, 11.7))
    cols = ["x_m", "altitude_m", "theta_deg", None, "vz_mps", "rotor_speed_rpm", "thrust_N", "power_W"]
    for ax, col in zip(axs.flat, cols):
        for i, (name, h) in enumerate(runs):
            if col is None:
                psi = np.radians(h.get("psi_deg", np.zeros_like(h["t_s"])))
                v = h["vx_mps"] * np.cos(psi) + h["vy_mps"] * np.sin(psi)
            else:
                v = h.get(col)
            if v is not None:
                ax.plot(h["t_s"], v, styles[i % 4], label=name)
        ax.set_xlabel("time (s)")
        ax.set_ylabel(col or "forward velocity (m/s)")
        ax.grid(True)
    axs[0, 0].legend()
    fig.tight_layout()
    pdf.savefig(fig)
    plt.close(fig)


def lines(ax, rows, xk, yk, gk, flt):
    for g in uniq(rows, gk, flt) if gk else [None]:
        f = dict(flt or {})
        if g is not None:
            f[gk] = g
        xs = uniq(rows, xk, f)
        ys = [next((num(r, yk) for r in rows if passes(r, f) and num(r, xk) == x), math.nan) for x in xs]
        ax.plot(xs, ys, "o-", label=f"{g:g}" if g is not None else None)
    ax.set_xlabel(xk)
    ax.set_ylabel(yk)
    ax.grid(True)
    ax.legend()


def main():
    work, out = sys.argv[1], sys.argv[2]
    with PdfPages(out) as pdf:
        val = os.path.join(work, "validation", "validation.csv")
        if os.path.exists(val):
            with open(val, newline="") as fp:
                rows = list(csv.reader(fp))
            fig, ax = plt.subplots(figsize=(8.3, 11.7))
            ax.axis("off")
            colours = [["#cdeecd" if r[7] == "1" else "#fac8c2"] * len(r) for r in rows[1:]]
            ax.table(cellText=rows[1:], colLabels=rows[0], cellColours=colours or None, loc="upper center")
            pdf.savefig(fig)
            plt.close(fig)
        runs = [(n, history(work, n)) for n in ("system1", "system2")]
        runs = [(n, h) for n, h in runs if h is not None]
        if runs:
            path_pages(pdf, runs)
        c2 = study(work, "c2")
        if c2:
            bat, imm, off = pick(c2, "vehicle.battery_mAh", 250), pick(c2, "vehicle.im_mass_g", 6), pick(c2, "vehicle.im_offset_cm", 6)
            f = {"vehicle.battery_mAh": bat, "vehicle.im_mass_g": imm}
            fig, axs = plt.subplots(2, 2, figsize=(8.3, 11.7))
            for ax, (zk, cm) in zip(axs.flat, [("distance_m", "viridis"), ("launch_pitch_deg", "coolwarm"),
                                               ("max_altitude_m", "viridis"), ("total_range_m", "magma")]):
                heat(ax, c2, "vehicle.im_offset_cm", "rotor.speed_rpm", zk, f, zk, cm, zk)
            fig.tight_layout()
            pdf.savefig(fig)
            plt.close(fig)
            fig, axs = plt.subplots(2, 2, figsize=(8.3, 11.7))
            lines(axs[0, 0], c2, "rotor.speed_rpm", "hops_per_battery", "vehicle.battery_mAh",
                  {"vehicle.im_mass_g": imm, "vehicle.im_offset_cm": off})
            ms = uniq(c2, "vehicle.im_mass_g", {"vehicle.battery_mAh": bat})
            best = [max((r for r in c2 if passes(r, {"vehicle.battery_mAh": bat, "vehicle.im_mass_g": m})),
                        key=lambda r: num(r, "total_range_m")) for m in ms]
            axs[0, 1].plot(ms, [num(b, "rotor.speed_rpm") for b in best], "o-")
            axs[1, 0].plot(ms, [num(b, "total_range_m") for b in best], "s-")
            lines(axs[1, 1], c2, "vehicle.im_offset_cm", "total_range_m", "vehicle.battery_mAh",
                  {"rotor.speed_rpm": pick(c2, "rotor.speed_rpm", 4000), "vehicle.im_mass_g": imm})
            fig.tight_layout()
            pdf.savefig(fig)
            plt.close(fig)
        c3 = study(work, "c3")
        if c3:
            masses = uniq(c3, "vehicle.mass_scale")[:6] or [None]
            fig, axs = plt.subplots(3, 2, figsize=(8.3, 11.7))
            for ax, m in zip(axs.flat, masses):
                heat(ax, c3, "vehicle.im_offset_cm", "rotor.speed_rpm", "total_range_m",
                     {"vehicle.mass_scale": m} if m is not None else {}, f"{m}", "magma")
            fig.tight_layout()
            pdf.savefig(fig)
            plt.close(fig)
        c4 = study(work, "c4")
        if c4:
            imm = pick(c4, "vehicle.im_mass_g", 6)
            fig, axs = plt.subplots(2, 2, figsize=(8.3, 11.7))
            for ax, zk in zip(axs.flat, ["hops_per_battery", "total_range_m", "max_altitude_m"]):
                heat(ax, c4, "rotor.pulse_s", "rotor.speed_rpm", zk, {"vehicle.im_mass_g": imm}, zk)
            p2 = pick(c4, "rotor.pulse_s", 2)
            for m in uniq(c4, "vehicle.im_mass_g", {"rotor.pulse_s": p2}):
                rs = [r for r in c4 if passes(r, {"rotor.pulse_s": p2, "vehicle.im_mass_g": m})]
                axs[1, 1].plot([num(r, "max_altitude_m") for r in rs], [num(r, "total_range_m") for r in rs], "o-")
            fig.tight_layout()
            pdf.savefig(fig)
            plt.close(fig)
        c5 = study(work, "c5")
        if c5:
            fig, ax = plt.subplots(figsize=(8.3, 8))
            ell = study(work, "c5", "ellipses.csv") or []
            for i, w in enumerate(uniq(c5, "wind.speed_mps")):
                rs = [r for r in c5 if passes(r, {"wind.speed_mps": w})]
                ax.plot([num(r, "range_m") for r in rs], [num(r, "cross_range_m") for r in rs], "o", ms=3,
                        color=f"C{i}", label=f"{w:g} m/s")
                for e in ell:
                    if abs(num(e, "wind_speed_mps") - w) < 1e-9:
                        ax.add_patch(Ellipse((num(e, "center_x_m"), num(e, "center_y_m")),
                                             2 * num(e, "semi_major_m"), 2 * num(e, "semi_minor_m"),
                                             angle=num(e, "angle_deg"), fill=False, color=f"C{i}"))
            ax.plot([0], [0], "kD", label="start")
            for az in (0, 90, 180, 270):
                ax.annotate("", xy=(0.5 * math.cos(math.radians(az)), 0.5 * math.sin(math.radians(az))),
                            xytext=(0, 0), arrowprops=dict(arrowstyle="->", color="0.4"))
            ax.set_aspect("equal", adjustable="datalim")
            ax.grid(True)
            ax.legend()
            pdf.savefig(fig)
            plt.close(fig)
            be = study(work, "c5", "breakeven.csv")
            if be:
                fig, ax = plt.subplots(figsize=(8.3, 4))
                ax.plot([num(r, "im_mass_g") for r in be], [num(r, "head_wind_mps") for r in be], "o-")
                ax.grid(True)
                pdf.savefig(fig)
                plt.close(fig)
        for name in ("shaping_around", "shaping_over"):
            h = history(work, name)
            if h is None:
                continue
            path_pages(pdf, [(name, h)], equal=True)
            fig, axs = plt.subplots(2, 1, figsize=(8.3, 6))
            axs[0].plot(h["t_s"], h["rotor_speed_rpm"])
            for k in ("im_azimuth_deg", "im_pitch_deg"):
                if k in h:
                    axs[1].plot(h["t_s"], h[k], label=k)
            axs[1].legend()
            pdf.savefig(fig)
            plt.close(fig)
        for name in ("jgcd_validation", "hop_sequence"):
            h = history(work, name)
            if h is not None:
                path_pages(pdf, [(name, h)])
        c7 = study(work, "c7")
        if c7:
            fig, ax = plt.subplots(figsize=(8.3, 5))
            lines(ax, c7, "rotor.speed_rpm", "max_altitude_m", "rotor.pulse_s", None)
            pdf.savefig(fig)
            plt.close(fig)
    t1 = time.monotonic()
    print(f"mpl_import_s {T_IMPORT - T0:.3f}")
    print(f"mpl_draw_s {t1 - T_IMPORT:.3f}")


if __name__ == "__main__":
    main()
