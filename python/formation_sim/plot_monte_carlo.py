"""The Monte Carlo figures of formation_sim.plot (docs/monte-carlo.md), for a file with a
/monte_carlo group, each titled with the scenario and the number of runs:

  mc_iae_difference  histogram of the paired IAE difference mmpc - smpc [m s], with zero, the 95%
                     bootstrap interval of its mean (as `compare` gives it) and the +-2% tolerance
                     band converted to m s by SMPC's median IAE (the conversion in the legend)
  mc_paired_iae      MMPC's IAE against SMPC's per run, with y = x and y = (1 +- 2%) x
  mc_metrics         every per-run metric with a better direction per controller (box plots);
                     the names, units and directions read from the file (Result.metric_table)
  mc_map_<key>       for a varied 2-vector key such as follower.relative: the relative paired IAE
                     difference over the drawn values, the colour scale centred at zero
                     (symmetric logarithmic beyond the tolerance) and labelled

Reads the file through formation_sim (Result.monte_carlo, docs/python.md)."""
import numpy as np

TOLERANCE = 0.02  # compare's default --tolerance (docs/monte-carlo.md, "The verdict")


def _title(result, what, n):
    name = getattr(result, "name", "") or "Monte Carlo"
    return f"{name}: {what} ({n} paired runs)"


def _difference_histogram(ax, d, attrs, smpc_iae, n):
    finite = d[np.isfinite(d)]
    band = TOLERANCE * float(np.nanmedian(smpc_iae))
    spread = float(np.max(np.abs(finite))) if finite.size else 0.0
    wide = spread > 100 * band > 0  # e.g. runs that diverge: a symmetric log axis
    if wide:
        edges = np.concatenate([-np.logspace(np.log10(band / 10), np.log10(spread * 1.01), 30)[::-1],
                                np.logspace(np.log10(band / 10), np.log10(spread * 1.01), 30)])
        ax.set_xscale("symlog", linthresh=band)
    else:
        edges = max(10, int(np.sqrt(n)))
    ax.hist(finite, bins=edges, color="#888888", label="runs")
    ax.axvspan(-band, band, color="tab:green", alpha=0.15,
               label=f"±{100 * TOLERANCE:g}% tolerance: ±{band:.4g} m s "
                     f"(× SMPC's median IAE {band / TOLERANCE:.4g} m s)")
    if "iae_diff_ci95_lo_m_s" in attrs:
        lo, hi = attrs["iae_diff_ci95_lo_m_s"], attrs["iae_diff_ci95_hi_m_s"]
        ax.axvspan(lo, hi, color="tab:red", alpha=0.35,
                   label=f"95% bootstrap CI of the mean [{lo:.4g}, {hi:.4g}]")
        ax.axvline(attrs["iae_diff_mean_m_s"], color="tab:red",
                   label=f"mean {attrs['iae_diff_mean_m_s']:.4g} "
                         f"(Wilcoxon p = {attrs['iae_p_value']:.3g})")
    ax.axvline(0, color="black", lw=1.0, label="zero")
    ax.set_xlabel("IAE MMPC − IAE SMPC [m s]" + ("  (symmetric log axis)" if wide else ""))
    ax.set_ylabel("runs")
    ax.legend(loc="best", fontsize=8)


def _paired_scatter(ax, smpc, mmpc):
    ok = np.isfinite(smpc) & np.isfinite(mmpc)
    x, y = smpc[ok], mmpc[ok]
    ax.scatter(x, y, s=12, color="tab:blue", alpha=0.7, label="one run")
    lo, hi = float(min(x.min(), y.min())), float(max(x.max(), y.max()))
    if hi > 100 * lo > 0:
        ax.set_xscale("log")
        ax.set_yscale("log")
        line = np.geomspace(lo, hi, 50)
    else:
        pad = 0.02 * (hi - lo) if hi > lo else 1.0
        line = np.linspace(lo - pad, hi + pad, 50)
    ax.plot(line, line, color="black", lw=1.0, label="y = x")
    for sign in (1, -1):
        ax.plot(line, (1 + sign * TOLERANCE) * line, color="tab:green", lw=0.8, ls="--",
                label=f"y = (1 ± {100 * TOLERANCE:g}%) x" if sign > 0 else None)
    ax.set_xlabel("IAE SMPC [m s]")
    ax.set_ylabel("IAE MMPC [m s]")
    ax.set_aspect("equal", adjustable="datalim")
    ax.legend(loc="upper left", fontsize=8)
    ax.text(0.98, 0.02, f"below y = x: MMPC lower ({int(np.sum(y < x))} of {x.size} runs)",
            transform=ax.transAxes, ha="right", va="bottom", fontsize=8)


def _metrics(result, mc):
    """The per-run metrics to show, in the file's order, with their axis labels: every one the
    file gives a better direction (older files: every per-run array, direction unknown)."""
    per_run = [c.split("/", 1)[1] for c in mc.columns if "/" in c and not c.startswith("varied/")]
    shown = {}
    for name, info in result.metric_table.items():
        if name in per_run and info["better"] != "none":
            units = f" [{info['units']}]" if info["units"] else ""
            better = f", {info['better']} is better" if info["better"] else ""
            shown[name] = f"{name}{units}{better}"
    return shown


def figures(result, folder, fmt, dpi, save, suffix=""):
    """Writes the figures of a formation_sim.Result with save(fig, folder, filename, dpi,
    written), each file name ending in suffix; returns the paths."""
    written = []
    mc = result.monte_carlo
    if mc is None:
        return written
    ctrls = list(dict.fromkeys(c.split("/", 1)[0] for c in mc.columns
                               if "/" in c and not c.startswith("varied/")))
    metrics = _metrics(result, mc)
    col = {c: {m: mc[f"{c}/{m}"].to_numpy(dtype=float) for m in list(metrics) + ["iae_m_s"]
               if f"{c}/{m}" in mc.columns} for c in ctrls}
    varied = {}
    for name in mc.columns:
        if name.startswith("varied/"):
            key = name[len("varied/"):].split("[", 1)[0]
            varied.setdefault(key, []).append(mc[name].to_numpy(dtype=float))
    attrs = mc.attrs["monte_carlo"]
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.colors as mcolors
    import matplotlib.pyplot as plt
    n = len(mc)
    paired = "smpc" in col and "mmpc" in col and n > 0
    if paired:
        smpc, mmpc = col["smpc"]["iae_m_s"], col["mmpc"]["iae_m_s"]
        fig, ax = plt.subplots(figsize=(8, 5))
        _difference_histogram(ax, mmpc - smpc, attrs, smpc, n)
        ax.set_title(_title(result, "paired IAE difference MMPC − SMPC", n))
        fig.tight_layout()
        save(fig, folder, f"mc_iae_difference{suffix}.{fmt}", dpi, written)
        fig, ax = plt.subplots(figsize=(6.5, 6))
        _paired_scatter(ax, smpc, mmpc)
        ax.set_title(_title(result, "IAE per run, MMPC against SMPC", n))
        fig.tight_layout()
        save(fig, folder, f"mc_paired_iae{suffix}.{fmt}", dpi, written)
    if ctrls and metrics:
        rows = -(-len(metrics) // 3)
        fig, axes = plt.subplots(rows, 3, figsize=(11, 3 * rows), squeeze=False)
        for ax in axes.flat[len(metrics):]:
            ax.set_visible(False)
        for ax, (m, label) in zip(axes.flat, metrics.items()):
            data = [col[c][m][np.isfinite(col[c][m])] for c in ctrls if m in col[c]]
            ax.boxplot(data, labels=[c.upper() for c in ctrls if m in col[c]])
            ax.set_title(label, fontsize=9)
        fig.suptitle(_title(result, "metrics per controller", n))
        fig.tight_layout()
        save(fig, folder, f"mc_metrics{suffix}.{fmt}", dpi, written)
    for key, parts in varied.items():
        if not paired or len(parts) != 2:
            continue
        smpc, mmpc = col["smpc"]["iae_m_s"], col["mmpc"]["iae_m_s"]
        rel = 100.0 * (mmpc - smpc) / smpc
        fig, ax = plt.subplots(figsize=(7.5, 6))
        lim = float(np.nanmax(np.abs(rel))) if np.isfinite(rel).any() else 1.0
        lim = max(lim, 2 * 100 * TOLERANCE)
        # Centred at zero: white is no difference; linear inside the tolerance, log beyond.
        norm = mcolors.SymLogNorm(linthresh=100 * TOLERANCE, vmin=-lim, vmax=lim, base=10)
        sc = ax.scatter(parts[0], parts[1], c=rel, cmap="RdBu_r", norm=norm, s=28,
                        edgecolors="0.6", linewidths=0.3)
        bar = fig.colorbar(sc, ax=ax)
        bar.set_label("(IAE MMPC − IAE SMPC) / IAE SMPC [%]\nblue: MMPC lower, red: SMPC lower; "
                      f"linear within ±{100 * TOLERANCE:g}%, log beyond", fontsize=8)
        ax.set_xlabel(f"{key}[0] (drawn, in the key's units)")
        ax.set_ylabel(f"{key}[1] (drawn, in the key's units)")
        ax.set_title(_title(result, f"relative IAE difference over {key}", n), fontsize=10)
        fig.tight_layout()
        save(fig, folder, f"mc_map_{key.replace('.', '_')}{suffix}.{fmt}", dpi, written)
    return written
