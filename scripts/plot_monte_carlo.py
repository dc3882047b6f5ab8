"""The Monte Carlo figures of scripts/plot.py (docs/monte-carlo.md), for a file with a
/monte_carlo group: the paired IAE difference mmpc - smpc (histogram with the 95% bootstrap
interval of its mean, as `compare` gives it), every metric per controller (box plots), and, when a
2-vector key such as follower.relative is varied, a map of the paired IAE difference over it.
Reads the file through formation_sim (Result.monte_carlo, docs/python.md)."""
import numpy as np

METRICS = ["settle_time_s", "iae_m_s", "final_error_m", "overshoot_x_m", "overshoot_y_m",
           "min_separation_m", "qp_failures", "solve_time_p50_us", "solve_time_p99_us"]


def figures(result, folder, fmt, dpi, save, suffix=""):
    """Writes the figures of a formation_sim.Result with save(fig, folder, filename, dpi,
    written), each file name ending in suffix; returns the paths."""
    written = []
    mc = result.monte_carlo
    if mc is None:
        return written
    ctrls = list(dict.fromkeys(c.split("/", 1)[0] for c in mc.columns
                               if "/" in c and not c.startswith("varied/")))
    col = {c: {m: mc[f"{c}/{m}"].to_numpy(dtype=float) for m in METRICS + ["iae_m_s"]
               if f"{c}/{m}" in mc.columns} for c in ctrls}
    varied = {}
    for name in mc.columns:
        if name.startswith("varied/"):
            key = name[len("varied/"):].split("[", 1)[0]
            varied.setdefault(key, []).append(mc[name].to_numpy(dtype=float))
    attrs = mc.attrs["monte_carlo"]
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    n = len(mc)
    paired = "smpc" in col and "mmpc" in col and n > 0
    if paired:
        d = col["mmpc"]["iae_m_s"] - col["smpc"]["iae_m_s"]
        fig, ax = plt.subplots(figsize=(7, 4.5))
        ax.hist(d[np.isfinite(d)], bins=max(10, int(np.sqrt(n))), color="#888888")
        if "iae_diff_ci95_lo_m_s" in attrs:
            lo, hi = attrs["iae_diff_ci95_lo_m_s"], attrs["iae_diff_ci95_hi_m_s"]
            ax.axvspan(lo, hi, color="tab:red", alpha=0.3, label="95% CI of the mean")
            ax.axvline(attrs["iae_diff_mean_m_s"], color="tab:red", label="mean")
            ax.set_title(f"paired IAE difference, {n} runs (Wilcoxon p = {attrs['iae_p_value']:.3g})")
        ax.axvline(0, color="black", lw=0.8)
        ax.set_xlabel("IAE mmpc - smpc [m s]")
        ax.set_ylabel("runs")
        if "iae_diff_ci95_lo_m_s" in attrs:
            ax.legend(loc="best")
        save(fig, folder, f"mc_iae_difference{suffix}.{fmt}", dpi, written)
    if ctrls:
        fig, axes = plt.subplots(3, 3, figsize=(11, 9))
        for ax, m in zip(axes.flat, METRICS):
            data = [col[c][m][np.isfinite(col[c][m])] for c in ctrls if m in col[c]]
            ax.boxplot(data, labels=[c.upper() for c in ctrls if m in col[c]])
            ax.set_title(m, fontsize=9)
        fig.suptitle(f"metrics over {n} runs")
        fig.tight_layout()
        save(fig, folder, f"mc_metrics{suffix}.{fmt}", dpi, written)
    for key, parts in varied.items():
        if not paired or len(parts) != 2:
            continue
        d = col["mmpc"]["iae_m_s"] - col["smpc"]["iae_m_s"]
        rel = d / col["smpc"]["iae_m_s"]
        fig, ax = plt.subplots(figsize=(7, 6))
        lim = np.nanmax(np.abs(rel)) if np.isfinite(rel).any() else 1.0
        sc = ax.scatter(parts[0], parts[1], c=rel, cmap="RdBu_r", vmin=-lim, vmax=lim, s=25)
        fig.colorbar(sc, ax=ax, label="(IAE mmpc - smpc) / IAE smpc  (blue: MMPC better)")
        ax.set_xlabel(f"{key}[0]")
        ax.set_ylabel(f"{key}[1]")
        ax.set_title(f"where MMPC helps: paired IAE difference over {key}")
        save(fig, folder, f"mc_map_{key.replace('.', '_')}{suffix}.{fmt}", dpi, written)
    return written
