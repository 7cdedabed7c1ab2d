"""Sweep the paper scenario's front from Python and plot it (matplotlib, if installed).

    PYTHONPATH=build/python python3 examples/plot_front.py [front.png]

Debian's python3-matplotlib draws the figure; without it the script prints the points.
"""
import sys

import stsopt

scenario = stsopt.Scenario("paper")
points = [p for p in stsopt.pareto(scenario, [a / 20 for a in range(1, 20)], verify=False)
          if p["converged"] and not p["dominated"]]
for p in points:
    print(f"alpha {p['alpha']:.2f}: {p['final_time']:.4f} s, {p['energy_total']:.5f} J")

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    print("matplotlib is not installed (apt-get install python3-matplotlib): no figure")
    sys.exit(0)

figure, axes = plt.subplots()
axes.plot([p["final_time"] for p in points], [p["energy_total"] for p in points], "o-")
for p in (points[0], points[len(points) // 2], points[-1]):
    axes.annotate(f"  alpha {p['alpha']:.2f}", (p["final_time"], p["energy_total"]))
axes.set_xlabel("final time t_f [s]")
axes.set_ylabel("grid energy E [J]")
axes.set_title(f"Time against energy: {scenario.name}")
out = sys.argv[1] if len(sys.argv) > 1 else "front.png"
figure.savefig(out, dpi=120)
print(f"wrote {out}")
