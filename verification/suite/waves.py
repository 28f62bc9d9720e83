"""What the wave cases read from a gauge's series: the crest of a passing wave."""
import numpy as np


def crest(t, eta, expected):
    """Time and height of the vertex of the least-squares parabola through the
    samples within 0.1 s of the highest one within 0.5 s of the expected
    crest time (so that a wave reflected later is not taken for the incident
    one); the highest sample itself where the parabola opens upward."""
    k = int(np.argmax(np.where(np.abs(t - expected) <= 0.5, eta, -np.inf)))
    near = np.abs(t - t[k]) <= 0.1 + 1e-9
    a, b, c = np.polyfit(t[near] - t[k], eta[near], 2)
    if a >= 0.0:
        return t[k], eta[k]
    s = -b / (2.0 * a)
    return t[k] + s, c - b * b / (4.0 * a)


def still_level(t, eta, front, window=0.3):
    """A gauge's mean reading over the `window` seconds before `front`, the
    time the wave reaches it: the still-water level the wave is measured from
    (the free surface settles as a run starts, so a level read elsewhere or
    earlier would count the settling as wave height)."""
    return eta[(t >= front - window) & (t <= front)].mean()


def plot_gauge_waves(rows, gauges, analytic, gauge_waves, title, path, depth, t_end):
    """One panel per gauge (name -> x): the analytic eta(t, x) beside each
    completed run's, gauge_waves(out_dir) giving (t, {name: eta}); titles from
    title(name, x). Writes `path`."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(len(gauges), 1, figsize=(8, 7), sharex=True)
    tt = np.linspace(0.0, t_end, 1000)
    for ax, (g, x) in zip(axes, gauges.items()):
        ax.plot(tt, analytic(tt, x), color="0.4", lw=1.5, label="analytic")
        for r in sorted(rows, key=lambda r: (r["scheme"], -r["spacing"])):
            t, waves = gauge_waves(r["out_dir"])
            ax.plot(t, waves[g], lw=0.9, label=f"{r['scheme']} d/dx {depth / r['spacing']:.0f}")
        ax.set_ylabel(f"{g} eta (m)")
        ax.set_title(title(g, x), fontsize=9)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=7, ncol=3)
    axes[-1].set_xlabel("t (s)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
