"""The Monte Carlo figures of scripts/plot.py (docs/monte-carlo.md), for a file with a
/monte_carlo group: the paired IAE difference mmpc - smpc (histogram with the 95% bootstrap
interval of its mean, as `compare` gives it), every metric per controller (box plots), and, when a
2-vector key such as follower.relative is varied, a map of the paired IAE difference over it."""
import h5py
import numpy as np

METRICS = ["settle_time_s", "iae_m_s", "final_error_m", "overshoot_x_m", "overshoot_y_m",
           "min_separation_m", "qp_failures", "solve_time_p50_us", "solve_time_p99_us"]


def figures(path, folder, fmt, dpi, save):
    """Writes the figures with save(fig, folder, filename, dpi, written); returns the paths."""
    written = []
    with h5py.File(path, "r") as f:
        if "monte_carlo" not in f:
            return written
        mc = f["monte_carlo"]
        ctrls = [name for name in mc if name not in ("seed", "varied")
                 and isinstance(mc[name], h5py.Group)]
        col = {c: {m: mc[c][m][()] for m in mc[c]} for c in ctrls}
        varied = {k: mc["varied"][k][()] for k in mc["varied"]} if "varied" in mc else {}
        attrs = dict(mc.attrs)
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    n = len(next(iter(col.values()))["iae_m_s"]) if col else 0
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
        ax.legend(loc="best")
        save(fig, folder, f"mc_iae_difference.{fmt}", dpi, written)
    if ctrls:
        fig, axes = plt.subplots(3, 3, figsize=(11, 9))
        for ax, m in zip(axes.flat, METRICS):
            data = [col[c][m][np.isfinite(col[c][m])] for c in ctrls]
            ax.boxplot(data, labels=[c.upper() for c in ctrls])
            ax.set_title(m, fontsize=9)
        fig.suptitle(f"metrics over {n} runs")
        fig.tight_layout()
        save(fig, folder, f"mc_metrics.{fmt}", dpi, written)
    for key, values in varied.items():
        if not paired or values.ndim != 2:
            continue
        d = col["mmpc"]["iae_m_s"] - col["smpc"]["iae_m_s"]
        rel = d / col["smpc"]["iae_m_s"]
        fig, ax = plt.subplots(figsize=(7, 6))
        lim = np.nanmax(np.abs(rel)) if np.isfinite(rel).any() else 1.0
        sc = ax.scatter(values[:, 0], values[:, 1], c=rel, cmap="RdBu_r", vmin=-lim, vmax=lim, s=25)
        fig.colorbar(sc, ax=ax, label="(IAE mmpc - smpc) / IAE smpc  (blue: MMPC better)")
        ax.set_xlabel(f"{key}[0]")
        ax.set_ylabel(f"{key}[1]")
        ax.set_title(f"where MMPC helps: paired IAE difference over {key}")
        save(fig, folder, f"mc_map_{key.replace('.', '_')}.{fmt}", dpi, written)
    return written
