#!/usr/bin/env python3
"""The seed turning circle over many seeds: the table of results/seed_turning_circle/README.md.

Usage:
    scripts/seed_table.py BINARY CONFIG OUT_DIR SEEDS   # e.g. target/release/rollrisk
                                                          # configs/seed_turning_circle.toml
                                                          # /tmp/seeds 1-20
Runs `BINARY simulate` for each seed into OUT_DIR/seed_N (a folder that already holds a
summary.json is read, not rerun) and prints, per seed and as mean [range] over the seeds:

- the speed through water: the least and greatest one-minute mean from the execute on;
- max |roll| per sector of relative heading (summary.json `roll_by_heading`) and the
  sector of the run's largest roll, with the relative heading the ship had one roll
  decay time T_d = 1/(zeta omega_phi) before that peak (where the roll was built up);
- in the stern-quartering sector: the roll's spectral peak (Hann periodogram of each
  pass through the sector less its linear trend, zero-padded, summed over the passes) and the encounter
  spectrum of the sea (the sea's JONSWAP spectrum mapped through
  omega_e = |omega - omega^2 U cos(mu)/g| at each recorded (U, mu) of the sector, averaged):
  its peak and the share of the wave variance met within +-10 % of omega_phi; the same
  share in the beam sector.

The JONSWAP spectrum is the ITTC form the engine uses (docs: the sea's `t1_s` is the mean
period T1, gamma the peak enhancement; sigma 0.07/0.09), only its shape matters here.
"""

import json
import math
import pathlib
import subprocess
import sys

import numpy as np
import pyarrow.parquet as pq

G = 9.80665
EXECUTE_S = {}
SECTORS = ["following", "stern_quartering", "beam", "bow_quartering", "head"]
SECTOR_EDGES = [(0, 15), (15, 75), (75, 105), (105, 165), (165, 180.0001)]


def sector_of(mu_deg):
    """The sector of a relative wave heading in [0, 360) (0 following, 180 head seas)."""
    a = abs(((mu_deg + 180.0) % 360.0) - 180.0)
    for name, (lo, hi) in zip(SECTORS, SECTOR_EDGES):
        if lo <= a < hi:
            return name
    return "head"


def jonswap(omega, hs, t1, gamma):
    """ITTC JONSWAP spectral density (m^2 s/rad) for Hs, T1 and gamma."""
    sigma = np.where(omega <= 5.24 / t1, 0.07, 0.09)
    y = np.exp(-(((0.191 * omega * t1 - 1.0) / (math.sqrt(2.0) * sigma)) ** 2))
    base = 155.0 * hs**2 / (t1**4 * omega**5) * np.exp(-944.0 / (t1**4 * omega**4))
    return base * 0.658 * gamma**y


def run(binary, config, out, seed):
    folder = out / f"seed_{seed}"
    if (folder / "summary.json").is_file():
        return folder
    text = pathlib.Path(config).read_text()
    lines = []
    for line in text.splitlines():
        if line.startswith("seed ="):
            line = f"seed = {seed}"
        if line.startswith("ship ="):
            ship = line.split("=", 1)[1].strip().strip('"')
            line = f'ship = "{(pathlib.Path(config).parent / ship).resolve()}"'
        lines.append(line)
    out.mkdir(parents=True, exist_ok=True)
    cfg = out / f"seed_{seed}.toml"
    cfg.write_text("\n".join(lines) + "\n")
    subprocess.run([binary, "simulate", str(cfg), "--out", str(folder), "--quiet"], check=True)
    return folder


def passes(mask):
    """(start, end) index pairs of the runs of True in mask."""
    edges = np.diff(np.concatenate([[0], mask.astype(int), [0]]))
    return list(zip(np.flatnonzero(edges == 1), np.flatnonzero(edges == -1)))


def analyse(folder, omega_phi, zeta, execute_s):
    s = json.loads((folder / "summary.json").read_text())
    t = pq.read_table(folder / "timeseries.parquet").to_pydict()
    ts = np.array(t["t_s"])
    dt = ts[1] - ts[0]
    speed = np.array(t["speed_kn"])
    roll = np.array(t["roll_deg"])
    mu = np.array([np.nan if h is None else h for h in t["heading_deg"]])
    u = np.hypot(np.array(t["u_m_s"]), np.array(t["v_m_s"]))
    after = ts >= execute_s
    window = int(round(60.0 / dt))
    sp = speed[after]
    means = sp[: len(sp) // window * window].reshape(-1, window).mean(axis=1)
    row = {"speed_lo": means.min(), "speed_hi": means.max()}
    by = {b["sector"]: b for b in s["roll_by_heading"]}
    for name in SECTORS:
        row[name] = by[name]["max_abs_roll_deg"]
    row["largest"] = max(SECTORS, key=lambda n: row[n] if row[n] is not None else -1)
    k = int(np.argmax(np.abs(roll)))
    lag = int(round(1.0 / (zeta * omega_phi) / dt))
    row["peak_t"] = ts[k]
    row["peak_mu"] = mu[k]
    row["built_mu"] = mu[max(k - lag, 0)]
    row["built_sector"] = sector_of(mu[max(k - lag, 0)])

    sectors = np.array([sector_of(m) if np.isfinite(m) else "" for m in mu])
    # Roll spectrum over the stern-quartering passes.
    nfft = 4096
    freqs = 2.0 * np.pi * np.fft.rfftfreq(nfft, dt)
    power = np.zeros_like(freqs)
    for a, b in passes((sectors == "stern_quartering") & after):
        if (b - a) * dt < 20.0:  # a pass lasts about 40 s at 1.5 deg/s of turn
            continue
        seg = roll[a:b]
        x = np.arange(len(seg))
        seg = seg - np.polyval(np.polyfit(x, seg, 1), x)  # the heel's drift taken out
        w = np.hanning(len(seg))
        power += np.abs(np.fft.rfft(seg * w, nfft)) ** 2
    band = (freqs > 0.15) & (freqs < 1.5)  # periods 4-42 s
    row["sq_roll_peak_s"] = 2.0 * np.pi / freqs[band][np.argmax(power[band])]
    row["sq_roll_period_s"] = by["stern_quartering"]["roll_period_s"]
    row["sq_pass_s"] = np.mean([(b - a) * dt for a, b in passes((sectors == "stern_quartering") & after)])

    # Where the roll is built up: the envelope A of the roll near its natural frequency
    # (the analytic signal of the roll band-passed to 0.2-0.45 rad/s) and its growth rate
    # d ln A/dt, and the envelope of the wave-frequency roll (0.5-1.5 rad/s), averaged per
    # sector and side: the sector's half with mu in (0, 180) and the one with mu in
    # (180, 360), which the starboard turn meets in the order head, (180, 360) side...
    spectrum = np.fft.fft(roll[after] - roll[after].mean())
    f = 2.0 * np.pi * np.abs(np.fft.fftfreq(len(spectrum), dt))
    h = np.zeros(len(spectrum))
    h[0] = 1.0
    h[1 : (len(spectrum) + 1) // 2] = 2.0

    def envelope(lo, hi):
        return np.abs(np.fft.ifft(spectrum * ((f > lo) & (f < hi)) * h))

    resonant, wave = envelope(0.2, 0.45), envelope(0.5, 1.5)
    growth = np.gradient(np.log(np.maximum(resonant, 1e-6)), dt)
    sec_after = sectors[after]
    side = np.where((mu[after] % 360.0) < 180.0, "a", "b")
    for name in SECTORS:
        for sd in ("a", "b"):
            chosen = (sec_after == name) & (side == sd)
            key = f"{name}_{sd}"
            row[f"{key}_growth"] = growth[chosen].mean() if chosen.any() else float("nan")
            row[f"{key}_resonant"] = resonant[chosen].mean() if chosen.any() else float("nan")
            row[f"{key}_wave"] = wave[chosen].mean() if chosen.any() else float("nan")
            row[f"{key}_max"] = np.abs(roll[after][chosen]).max() if chosen.any() else float("nan")

    sea = s["sea"]
    omega = np.linspace(0.15, 3.0, 6000)
    weight = jonswap(omega, sea["height_m"], sea["period_s"], 3.3) * (omega[1] - omega[0])
    bins = np.arange(0.0, 2.0, 0.01)
    for name in ["following", "stern_quartering", "beam"]:
        chosen = np.flatnonzero((sectors == name) & after)
        hist = np.zeros(len(bins) - 1)
        share = 0.0
        for i in chosen:
            we = np.abs(omega - omega**2 * u[i] * math.cos(math.radians(mu[i])) / G)
            inside = (we >= 0.9 * omega_phi) & (we <= 1.1 * omega_phi)
            share += weight[inside].sum() / weight.sum()
            hist += np.histogram(we, bins=bins, weights=weight)[0]
        row[f"{name}_share"] = share / max(len(chosen), 1)
        if name == "stern_quartering":
            row["sq_encounter_peak_s"] = 2.0 * np.pi / (bins[np.argmax(hist[5:]) + 5] + 0.005)
    return row


def fmt_range(values, digits=1):
    v = np.array(values, dtype=float)
    return f"{v.mean():.{digits}f} [{v.min():.{digits}f}, {v.max():.{digits}f}]"


def main():
    binary, config, out, seeds = sys.argv[1:5]
    for line in pathlib.Path(config).read_text().splitlines():
        if line.startswith("execute_s"):
            EXECUTE_S[config] = line.split("=", 1)[1].strip()
    lo, hi = (int(x) for x in seeds.split("-"))
    out = pathlib.Path(out)
    rows = []
    for seed in range(lo, hi + 1):
        folder = run(binary, config, out, seed)
        s = json.loads((folder / "summary.json").read_text())
        omega_phi = 2.0 * math.pi / s["sea"]["seaway_roll_period_s"]
        # The equivalent linear damping ratio at 10 degrees (summary.json `roll_damping`).
        zeta = next(z["zeta"] for z in s["roll_damping"]["zeta_eq"] if z["amplitude_deg"] == 10.0)
        execute = float(EXECUTE_S.get(config, 120.0))
        rows.append((seed, analyse(folder, omega_phi, zeta, execute)))
    head = ["seed", "speed 1-min means, kn"] + [f"max \\|φ\\| {n.replace('_', ' ')}, °" for n in SECTORS]
    head += ["largest in", "peak at μ", "μ one T_d before", "SQ roll spectral peak, s",
             "SQ up-crossing period, s", "SQ pass, s", "SQ encounter peak, s", "SQ share near ω_φ", "beam share near ω_φ"]
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))
    for seed, r in rows:
        cells = [str(seed), f"{r['speed_lo']:.2f}–{r['speed_hi']:.2f}"]
        cells += [f"{r[n]:.1f}" for n in SECTORS]
        cells += [r["largest"].replace("_", " "), f"{r['peak_mu']:.0f}°",
                  f"{r['built_mu']:.0f}° ({r['built_sector'].replace('_', ' ')})",
                  f"{r['sq_roll_peak_s']:.1f}", f"{r['sq_roll_period_s']:.1f}", f"{r['sq_pass_s']:.0f}",
                  f"{r['sq_encounter_peak_s']:.1f}",
                  f"{100 * r['stern_quartering_share']:.0f} %", f"{100 * r['beam_share']:.0f} %"]
        print("| " + " | ".join(cells) + " |")
    rs = [r for _, r in rows]
    cells = ["mean [range]",
             f"{min(r['speed_lo'] for r in rs):.2f}–{max(r['speed_hi'] for r in rs):.2f}"]
    cells += [fmt_range([r[n] for r in rs]) for n in SECTORS]
    counts = {n: sum(r["largest"] == n for r in rs) for n in SECTORS}
    cells += [", ".join(f"{n.replace('_', ' ')} {c}" for n, c in counts.items() if c), "",
              ", ".join(f"{n.replace('_', ' ')} {c}" for n, c in
                        {n: sum(r["built_sector"] == n for r in rs) for n in SECTORS}.items() if c),
              fmt_range([r["sq_roll_peak_s"] for r in rs]),
              fmt_range([r["sq_roll_period_s"] for r in rs]),
              fmt_range([r["sq_pass_s"] for r in rs], 0),
              fmt_range([r["sq_encounter_peak_s"] for r in rs]),
              fmt_range([100 * r["stern_quartering_share"] for r in rs], 0) + " %",
              fmt_range([100 * r["beam_share"] for r in rs], 0) + " %"]
    print("| " + " | ".join(cells) + " |")
    print()
    print("| sector | side (μ) | share of wave variance met within ±10 % of ω_φ | max \\|φ\\|, ° "
          "| resonant roll envelope (0.2–0.45 rad/s), ° | its growth d ln A/dt, 1/s "
          "| wave-frequency roll envelope (0.5–1.5 rad/s), ° |")
    print("|---|---|---|---|---|---|---|")
    for n in SECTORS:
        for sd, label in (("a", "0–180°"), ("b", "180–360°")):
            key = f"{n}_{sd}"
            if not np.isfinite(rs[0][key + "_resonant"]):
                continue
            share = (fmt_range([100 * r[f"{n}_share"] for r in rs], 0) + " %") if f"{n}_share" in rs[0] else ""
            print(f"| {n.replace('_', ' ')} | {label} | {share} | {fmt_range([r[key + '_max'] for r in rs])} "
                  f"| {fmt_range([r[key + '_resonant'] for r in rs])} "
                  f"| {fmt_range([r[key + '_growth'] for r in rs], 4)} "
                  f"| {fmt_range([r[key + '_wave'] for r in rs])} |")


if __name__ == "__main__":
    main()
