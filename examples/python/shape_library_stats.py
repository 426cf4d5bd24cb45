"""Shape-library statistics, notebook style (each `# %%` cell runs on its own in Jupyter or VS Code).

Generates a library of Voronoi grains (the paper's section 2), prints the statistics of
docs/shape-library.md, the share of grains in the paper's 37.5-50 mm grading, text histograms, and,
with matplotlib (python3-matplotlib, optional), a figure of the distributions.

    python3 examples/python/shape_library_stats.py [--count N] [--seed S] [--out DIR]
"""
# %%
import argparse
import os

import ballast  # before numpy: it makes the build's numpy importable where the interpreter has none

import numpy as np

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--count", type=int, default=1000)
parser.add_argument("--seed", type=int, default=2024)
parser.add_argument("--out", default="shape-library-py")
args, _ = parser.parse_known_args()
os.makedirs(args.out, exist_ok=True)

# %% Generate (the paper's defaults: 5 x 5 x 5 cube of nuclei, l_min 0.75, 30-45 mm per axis) and save.
lib = ballast.ShapeLibrary.generate(count=args.count, seed=args.seed)
lib.save(os.path.join(args.out, "grains.lib"))
print(lib, "->", os.path.join(args.out, "grains.lib"))

# %% The statistics: a numpy array per statistic, one value per grain.
stats = lib.statistics()
summary = lib.summary()
print("%-22s %12s %12s %12s %12s" % ("statistic", "mean", "sd", "min", "max"))
for name, s in summary.items():
    print("%-22s %12.5g %12.5g %12.5g %12.5g" % (name, s["mean"], s["sd"], s["min"], s["max"]))

# %% The paper's grading: sieve sizes between 37.5 and 50 mm.
sieve_mm = 1e3 * stats["sieve"]
inside = np.mean((sieve_mm >= 37.5) & (sieve_mm <= 50.0))
print("sieve size in 37.5-50 mm: %.1f %% of the grains (%.1f %% below)" % (100 * inside, 100 * np.mean(sieve_mm < 37.5)))
print("corr(elongation, flatness) = %.3f" % np.corrcoef(stats["elongation"], stats["flatness"])[0, 1])


# %% Text histograms.
def histogram(values, bins=10, width=40, label=""):
    counts, edges = np.histogram(values, bins=bins)
    print(label)
    for c, lo, hi in zip(counts, edges[:-1], edges[1:]):
        print("  %8.4g - %-8.4g %s %d" % (lo, hi, "#" * int(round(width * c / counts.max())), c))


histogram(stats["faces"], bins=np.arange(stats["faces"].min() - 0.5, stats["faces"].max() + 1.5), label="faces")
histogram(sieve_mm, label="sieve size (mm)")

# %% A figure, when matplotlib is there.
try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    print("matplotlib is not installed (apt-get install python3-matplotlib): no figure")
else:
    fig, ax = plt.subplots(1, 3, figsize=(12, 3.5))
    ax[0].hist(sieve_mm, bins=30)
    ax[0].axvspan(37.5, 50, alpha=0.2, color="green")
    ax[0].set_xlabel("sieve size (mm)")
    ax[1].hist(stats["faces"], bins=np.arange(stats["faces"].min(), stats["faces"].max() + 2) - 0.5)
    ax[1].set_xlabel("faces")
    ax[2].scatter(stats["elongation"], stats["flatness"], s=4)
    ax[2].set_xlabel("elongation")
    ax[2].set_ylabel("flatness")
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "statistics.png"), dpi=100)
    print("figure:", os.path.join(args.out, "statistics.png"))
