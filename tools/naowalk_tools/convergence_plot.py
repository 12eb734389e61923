"""tools/optimize's convergence plot: per generation, the best candidate's value, the median
candidate's, and the best value found so far (matplotlib, Agg backend)."""
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (the backend must be chosen first)
from matplotlib.ticker import MaxNLocator  # noqa: E402


def plot_convergence(history, path, title, unit):
    """history: [{generation, best, median, best_so_far, failed}] in generation order."""
    generations = [entry["generation"] for entry in history]
    fig, ax = plt.subplots(figsize=(8, 4.5))
    ax.plot(generations, [e["best_so_far"] for e in history], "k-", lw=2, label="best so far")
    ax.plot(generations, [e["best"] for e in history], "o-", color="tab:blue", label="generation's best")
    # Failed or fallen walks pull a median far down; the axis keeps to the best values, and a
    # median below it is marked on its lower edge.
    best = [e["best"] for e in history]
    span = max(max(best) - min(best), 1e-9)
    bottom = min(best) - 0.5 * span
    medians = [e["median"] for e in history]
    ax.plot(generations, [max(m, bottom) for m in medians], "s--", color="tab:orange", label="generation's median")
    below = [(g, bottom) for g, m in zip(generations, medians) if m < bottom]
    if below:
        ax.plot(*zip(*below), "v", color="tab:orange", ms=9, label="median below the axis")
    failed = [(e["generation"], e["best"]) for e in history if e["failed"]]
    if failed:
        ax.plot(*zip(*failed), "x", color="tab:red", ms=10, label="generation with failed walks")
    ax.xaxis.set_major_locator(MaxNLocator(integer=True))
    ax.set_ylim(bottom, max(best) + 0.2 * span)
    ax.set_xlabel("generation")
    ax.set_ylabel("objective" + (" [%s]" % unit if unit else ""))
    ax.set_title(title)
    ax.grid(True, alpha=0.3)
    ax.legend(loc="lower right")
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path
